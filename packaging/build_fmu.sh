#!/usr/bin/env bash
# Builds the release library and packages, for every model of `models` below, target/fmu/NAME.fmu
# (FMI 2.0) and target/fmu/NAME-fmi3.fmu (FMI 3.0) around the same stripped library, which
# exports both APIs and every model (see packaging/packager).
# Honours CARGO_TARGET_DIR. Usage: packaging/build_fmu.sh [--windows]
#
# --windows also cross-compiles the library for x86_64-pc-windows-gnu in the Debian chroot of
# packaging/cross.sh (set up on first use: about 8 min here, then cached under target/cross/)
# and puts it beside the Linux one: binaries/win64/NAME.dll (FMI 2) and
# binaries/x86_64-windows/NAME.dll (FMI 3). scripts/windows_test.sh runs it under Wine.
#
# The FMU ships the library stripped: the release profile keeps debug info for the benches and
# scripts/count_instructions.sh, and it would make the FMU 2x and the .so 5x larger, all of
# which every master extracts before the first step. The debug info goes to
# target/fmu/FlexPlate.so.debug, which the shipped library names in its .gnu_debuglink (gdb
# finds it beside the library, or by build id under /usr/lib/debug/.build-id/). The DLL is
# built without debug info.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
out="$target/fmu"
windows=0
for arg in "$@"; do
    case "$arg" in
    --windows) windows=1 ;;
    *) echo "usage: packaging/build_fmu.sh [--windows]" >&2; exit 2 ;;
    esac
done

# Every packaged model: its modelIdentifier and the folder of its descriptions
# (FOLDER/modelDescription.xml for FMI 2, FOLDER/fmi3/modelDescription.xml for FMI 3).
models=(
    "FlexPlate modelDescription"
)

cargo build --release --lib -p flexplate
cargo build --release -p flexplate-packager
mkdir -p "$out"
objcopy --only-keep-debug "$target/release/libflexplate.so" "$out/FlexPlate.so.debug"
# --strip-all also drops .symtab (the dynamic symbols, the fmi2 exports, stay).
objcopy --strip-all --add-gnu-debuglink="$out/FlexPlate.so.debug" \
    "$target/release/libflexplate.so" "$out/FlexPlate.so"
libraries=(--library "$out/FlexPlate.so")

if [ "$windows" = 1 ]; then
    # In the chroot: the repository is /src, the build output /build (inside the cached chroot).
    # std is built from Debian's rust-web-src for the target (-Zbuild-std, hence RUSTC_BOOTSTRAP);
    # panic_unwind because every export catches panics (STYLE.md: never panic = "abort").
    start=$SECONDS
    packaging/cross.sh run env RUSTC_BOOTSTRAP=1 CARGO_TARGET_DIR=/build \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
        CARGO_PROFILE_RELEASE_DEBUG=0 sh -ec '
            cd /src
            cargo build --locked --release --lib -p flexplate --target x86_64-pc-windows-gnu \
                -Zbuild-std=std,panic_unwind
            x86_64-w64-mingw32-strip --strip-all -o /build/FlexPlate.dll \
                /build/x86_64-pc-windows-gnu/release/flexplate.dll'
    cp "$target/cross/root/build/FlexPlate.dll" "$out/FlexPlate.dll"
    echo "build_fmu.sh: Windows library in $((SECONDS - start)) s"
    libraries+=(--library "$out/FlexPlate.dll")
fi

for model in "${models[@]}"; do
    read -r name folder <<<"$model"
    for version in 2 3; do
        if [ "$version" = 2 ]; then
            md="$folder/modelDescription.xml" fmu="$out/$name.fmu"
        else
            md="$folder/fmi3/modelDescription.xml" fmu="$out/$name-fmi3.fmu"
        fi
        "$target/release/flexplate-packager" "${libraries[@]}" \
            --model-description "$root/$md" \
            --documentation "$root/packaging/documentation" \
            --output "$fmu"
    done
done
