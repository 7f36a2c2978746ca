#!/usr/bin/env bash
# The cross toolchain for the Windows binary: a Debian trixie chroot (debootstrap, minbase) with
# Debian's rustc-web, cargo-web and rust-web-src (the standard library's source, for
# -Zbuild-std), the MinGW-w64 cross compiler and Wine (and for aarch64 Linux, its gcc and
# qemu-user). The host's rustup toolchain has no
# Windows target and none can be fetched here; Debian's packages can.
#
#   packaging/cross.sh setup            create or update the chroot (idempotent; a no-op when done)
#   packaging/cross.sh run CMD [ARG..]  run CMD in the chroot, the repository at /src, as root
#
# Everything lives under ${CARGO_TARGET_DIR:-target}/cross/ (the chroot in root/; cargo's
# registry and the build output inside it), so a second run reuses it; rm -rf that folder to
# start over. The Debian mirror is the first non-security one in the machine's apt sources
# (FLEXPLATE_DEBIAN_MIRROR overrides it). /proc, /dev and /src are mounted only while a command
# runs and unmounted by a trap, also when it fails; mounts left by a killed run are removed first
# (a lock file keeps two runs from sharing the chroot).
# Needs root (debootstrap, chroot, mount), like CI.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
mkdir -p "$target/cross"
cross="$(cd "$target/cross" && pwd)"
chroot_dir="$cross/root"
suite=trixie
# (aarch64: build_fmu.sh --aarch64; its C compiler and libc, and qemu-user to run it.)
packages="rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 wine64 ca-certificates
    gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user"
packages="$(echo $packages)"
stamp="$chroot_dir/.flexplate-ready"
# A signal ends the script through exit, so the EXIT traps below unmount.
trap 'exit 130' INT
trap 'exit 143' TERM HUP
bootstrapped="$cross/.debootstrap-done"
# One user of the chroot at a time: a second waits (it would unmount the first one's mounts).
exec 9>"$cross/lock"
flock 9

# The first deb URI of a non-security suite in the machine's apt sources (deb822 or one-line).
mirror() {
    if [ -n "${FLEXPLATE_DEBIAN_MIRROR:-}" ]; then echo "$FLEXPLATE_DEBIAN_MIRROR"; return; fi
    local files=()
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && files+=("$f")
    done
    [ "${#files[@]}" -gt 0 ] || { echo "no apt sources found" >&2; return 1; }
    awk '
        FILENAME ~ /\.sources$/ {
            if ($0 ~ /^[ \t]*$/) { if (uri != "" && suites !~ /security/ && types ~ /(^| )deb( |$)/) { print uri; exit }
                                   uri = ""; suites = ""; types = ""; next }
            if ($1 == "URIs:") uri = $2
            if ($1 == "Suites:") { $1 = ""; suites = $0 }
            if ($1 == "Types:") { $1 = ""; types = $0 " " }
            next
        }
        $1 == "deb" && $0 !~ /security/ {
            for (i = 2; i <= NF; i++) if ($i !~ /^\[/ && $i !~ /\]$/) { print $i; exit }
        }
        ENDFILE { if (FILENAME ~ /\.sources$/ && uri != "" && suites !~ /security/ && types ~ /(^| )deb( |$)/) { print uri; exit }
                  uri = ""; suites = ""; types = "" }
    ' "${files[@]}" | head -n 1
}

# Unmounts everything under the chroot, deepest first (also what a killed run left).
unmount_all() {
    local m
    for m in $(awk -v r="$chroot_dir/" 'index($2, r) == 1 { print $2 }' /proc/mounts | sort -r); do
        umount "$m" 2>/dev/null || umount -l "$m"
    done
}

mount_all() {
    mkdir -p "$chroot_dir/proc" "$chroot_dir/dev" "$chroot_dir/src"
    mount -t proc proc "$chroot_dir/proc"
    mount --bind /dev "$chroot_dir/dev"
    mount --bind "$root" "$chroot_dir/src"
}

in_chroot() {
    # A clean environment: nothing of the host's toolchain, PATH or cargo settings leaks in.
    env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive \
        CARGO_HTTP_CAINFO=/etc/ssl/certs/host-ca.crt SSL_CERT_FILE=/etc/ssl/certs/host-ca.crt \
        CARGO_TERM_COLOR=never CI="${CI:-}" chroot "$chroot_dir" "$@"
}

setup() {
    if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$suite $packages" ]; then return; fi
    local t0=$SECONDS
    if ! command -v debootstrap >/dev/null; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
    fi
    if [ ! -f "$bootstrapped" ]; then
        local url
        url="$(mirror)"
        [ -n "$url" ] || { echo "cross.sh: no Debian mirror in the apt sources" >&2; exit 1; }
        echo "cross.sh: debootstrap $suite from the machine's mirror into $chroot_dir"
        # A half-made chroot of an interrupted run goes; never with a host folder mounted in it.
        unmount_all
        rm -rf --one-file-system "$chroot_dir"
        debootstrap --variant=minbase "$suite" "$chroot_dir" "$url" >"$cross/debootstrap.log" 2>&1 || {
            tail -n 30 "$cross/debootstrap.log" >&2
            exit 1
        }
        touch "$bootstrapped"
    fi
    # The crates registry is reached through the machine's CA bundle (a proxy may sign it).
    mkdir -p "$chroot_dir/etc/ssl/certs"
    cp "${SSL_CERT_FILE:-/etc/ssl/certs/ca-certificates.crt}" "$chroot_dir/etc/ssl/certs/host-ca.crt"
    cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf" 2>/dev/null || true
    trap unmount_all EXIT
    mount_all
    in_chroot apt-get update -qq
    in_chroot apt-get install -y -qq --no-install-recommends $packages >"$cross/apt.log" 2>&1 || {
        tail -n 30 "$cross/apt.log" >&2
        exit 1
    }
    in_chroot apt-get clean
    unmount_all
    trap - EXIT
    echo "$suite $packages" >"$stamp"
    echo "cross.sh: toolchain ready in $((SECONDS - t0)) s: $(in_chroot rustc --version)"
}

case "${1:-}" in
setup) setup ;;
run)
    shift
    [ "$#" -gt 0 ] || { echo "usage: cross.sh run CMD [ARG..]" >&2; exit 2; }
    setup
    unmount_all
    trap unmount_all EXIT
    mount_all
    in_chroot "$@"
    ;;
*)
    sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    [ "${1:-}" = --help ] || exit 2
    ;;
esac
