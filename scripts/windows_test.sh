#!/usr/bin/env bash
# The Windows test: the C API harness scripts/leakcheck.c (every FMI 2 entry point the Linux
# tests use: a bad GUID, wrong call orders, states got, set, serialized and deserialized into a
# second instance, reset, the paper's spin-up, the traditional model's divergence as fmi2Error)
# built twice from the same file: with gcc against the Linux library of target/fmu/FlexPlate.fmu,
# and with MinGW-w64 against its Windows DLL, run under Wine in the chroot of packaging/cross.sh.
# Each must pass on its own; then their printed values ("value NAME X") must agree: the largest
# difference, relative to the largest magnitude of the same output over the run, stays below
# BOUND. Then the FMI 3 driver scripts/leakcheck3.c under Wine against the DLL of
# FlexPlate-fmi3.fmu, which must be the same file. When FlexPlate-fmi3.fmu also carries
# binaries/aarch64-linux (build_fmu.sh --aarch64), both drivers are built with
# aarch64-linux-gnu-gcc and run under qemu-user against it, compared the same way.
#   scripts/windows_test.sh    (after packaging/build_fmu.sh --windows)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
bound=1e-9
fmu="$target/fmu/FlexPlate.fmu"
fmu3="$target/fmu/FlexPlate-fmi3.fmu"
# Inside the chroot this folder is /build/wintest.
work="$target/cross/root/build/wintest"
linux="$target/wintest-linux"
rm -rf "$work" "$linux"
mkdir -p "$work" "$linux"

# The shipped binaries and description, as a master would see them.
python3 - "$fmu" "$fmu3" "$work" "$linux" <<'EOF'
import sys, zipfile
fmu, fmu3, work, linux = sys.argv[1:]
with zipfile.ZipFile(fmu) as z:
    names = z.namelist()
    if "binaries/win64/FlexPlate.dll" not in names:
        sys.exit(f"{fmu} has no binaries/win64/FlexPlate.dll: run packaging/build_fmu.sh --windows")
    dll = z.read("binaries/win64/FlexPlate.dll")
    md = z.read("modelDescription.xml")
    open(f"{work}/FlexPlate.dll", "wb").write(dll)
    open(f"{work}/modelDescription.xml", "wb").write(md)
    open(f"{linux}/FlexPlate.so", "wb").write(z.read("binaries/linux64/FlexPlate.so"))
    open(f"{linux}/modelDescription.xml", "wb").write(md)
with zipfile.ZipFile(fmu3) as z:
    if z.read("binaries/x86_64-windows/FlexPlate.dll") != dll:
        sys.exit(f"{fmu3}: binaries/x86_64-windows/FlexPlate.dll is not the FMI 2 FMU's DLL")
    open(f"{work}/modelDescription3.xml", "wb").write(z.read("modelDescription.xml"))
    if "binaries/aarch64-linux/FlexPlate.so" in z.namelist():
        open(f"{work}/FlexPlate-aarch64.so", "wb").write(z.read("binaries/aarch64-linux/FlexPlate.so"))
EOF

# compare FILE PLATFORM: FILE's printed values against the Linux build's, within $bound.
compare() {
    python3 - "$linux/values.txt" "$1" "$bound" "$2" <<'EOF'
import sys
def values(path):
    rows = [line.split() for line in open(path) if line.startswith("value ")]
    return {name: float(x) for _, name, x in rows}
a, b, bound, other = values(sys.argv[1]), values(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
if not a or a.keys() != b.keys():
    sys.exit(f"windows_test: FAILED: the builds printed different values: {sorted(a.keys() ^ b.keys())}")
scale = {}
for name, x in a.items():
    series = name.split("@")[0]
    scale[series] = max(scale.get(series, 0.0), abs(x))
worst, where = max(
    (abs(a[n] - b[n]) / (scale[n.split("@")[0]] or 1.0), n) for n in a
)
print(f"windows_test: {len(a)} values, largest Linux-{other} difference {worst:.3g} "
      f"(relative to the output's peak, at {where}: {a[where]!r} vs {b[where]!r}), bound {bound:g}")
print(f"windows_test: peak tip_u3 Linux {a['peak_tip_u3']!r}, {other} {b['peak_tip_u3']!r}")
if not worst <= bound:
    sys.exit(f"windows_test: FAILED: the {other} build differs from the Linux build")
EOF
}

flags=(-std=c11 -O1 -Wall -Wextra -Werror)
start=$SECONDS
gcc "${flags[@]}" -D_GNU_SOURCE -o "$linux/leakcheck" scripts/leakcheck.c -ldl -lm
"$linux/leakcheck" "$linux/FlexPlate.so" "$linux/modelDescription.xml" 1 >"$linux/values.txt"
grep '^leakcheck:' "$linux/values.txt"
echo "windows_test: Linux harness passed in $((SECONDS - start)) s"

# Wine: no display, no prompts (mono and gecko not wanted), its prefix cached beside the build.
start=$SECONDS
packaging/cross.sh run env WINEPREFIX=/build/wine WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml=" \
    sh -ec '
        cd /build/wintest
        mkdir -p -m 700 /build/xdg
        export XDG_RUNTIME_DIR=/build/xdg
        for driver in leakcheck leakcheck3; do
            x86_64-w64-mingw32-gcc '"${flags[*]}"' -o $driver.exe /src/scripts/$driver.c
        done
        /usr/lib/wine/wine64 leakcheck.exe FlexPlate.dll modelDescription.xml 1 </dev/null >values.txt
        /usr/lib/wine/wine64 leakcheck3.exe FlexPlate.dll modelDescription3.xml 1 </dev/null >fmi3.txt
        /usr/lib/wine/wineserver -w' || {
    echo "windows_test: FAILED: a driver under Wine exited non-zero" >&2
    grep -v '^value ' "$work/values.txt" "$work/fmi3.txt" >&2 || true
    exit 1
}
tr -d '\r' <"$work/values.txt" >"$linux/values-windows.txt"
grep '^leakcheck:' "$linux/values-windows.txt"
tr -d '\r' <"$work/fmi3.txt"
echo "windows_test: Windows harness passed under Wine in $((SECONDS - start)) s"

compare "$linux/values-windows.txt" Windows

[ -f "$work/FlexPlate-aarch64.so" ] || exit 0
start=$SECONDS
packaging/cross.sh run sh -ec '
    cd /build/wintest
    for driver in leakcheck leakcheck3; do
        aarch64-linux-gnu-gcc '"${flags[*]}"' -D_GNU_SOURCE -o $driver-aarch64 /src/scripts/$driver.c -ldl -lm
    done
    run="qemu-aarch64 -L /usr/aarch64-linux-gnu"
    $run ./leakcheck-aarch64 ./FlexPlate-aarch64.so modelDescription.xml 1 >values-aarch64.txt
    $run ./leakcheck3-aarch64 ./FlexPlate-aarch64.so modelDescription3.xml 1' || {
    echo "windows_test: FAILED: a driver under qemu-aarch64 exited non-zero" >&2
    grep -v '^value ' "$work/values-aarch64.txt" >&2 || true
    exit 1
}
grep '^leakcheck:' "$work/values-aarch64.txt"
echo "windows_test: aarch64 harness passed under qemu-user in $((SECONDS - start)) s"
compare "$work/values-aarch64.txt" aarch64
