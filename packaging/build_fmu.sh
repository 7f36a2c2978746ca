#!/usr/bin/env bash
# Builds the release library and packages, for every model of `models` below, target/fmu/NAME.fmu
# (FMI 2.0) and target/fmu/NAME-fmi3.fmu (FMI 3.0) around the same stripped library, which
# exports both APIs and every model (see packaging/packager).
# Honours CARGO_TARGET_DIR. Usage: packaging/build_fmu.sh [--windows] [--aarch64] [--cross-check]
#
# Besides the binaries, modelDescription.xml and documentation/, every FMU carries what importers
# and users look for: documentation/licenses/ (LICENSE-MIT, LICENSE-APACHE, NOTICE), an icon
# (FMI 2 model.png, FMI 3 terminalsAndIcons/icon.png; packaging/icons.py draws them) and the
# reference results of one characteristic run in the FMI-LS-REF layout
# (extra/org.fmi-standard.fmi-ls-ref/, documentation/fmi-ls-ref.html). Those come from the FMU
# itself: it is packaged once, run through fmpy by packaging/reference.py (in the venv of
# scripts/venv.sh), and packaged again with the results; the library and the description do
# not change between the two.
# --cross-check also writes the FMI cross-check tree (rules v4.1) for every FMU to
# target/fmu/cross-check/fmus/{2.0,3.0}/cs/{linux64,win64}/FlexPlate/VERSION/MODEL/.
#
# --windows also cross-compiles the library for x86_64-pc-windows-gnu in the Debian chroot of
# packaging/cross.sh (set up on first use: about 8 min here, then cached under target/cross/)
# and puts it beside the Linux one: binaries/win64/NAME.dll (FMI 2) and
# binaries/x86_64-windows/NAME.dll (FMI 3). scripts/windows_test.sh runs it under Wine.
# --aarch64 builds aarch64-unknown-linux-gnu the same way, for the FMI 3 FMU only
# (binaries/aarch64-linux/NAME.so): FMI 2 names no aarch64 folder, and fmpy's FMI 2 looks in
# linux64 on any 64-bit Linux. scripts/windows_test.sh runs it under qemu-user.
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
windows=0 aarch64=0 cross_check=0
for arg in "$@"; do
    case "$arg" in
    --windows) windows=1 ;;
    --aarch64) aarch64=1 ;;
    --cross-check) cross_check=1 ;;
    *) echo "usage: packaging/build_fmu.sh [--windows] [--aarch64] [--cross-check]" >&2; exit 2 ;;
    esac
done

# Every packaged model: its modelIdentifier, the folder of its descriptions
# (FOLDER/fmi2/modelDescription.xml, FOLDER/fmi3/modelDescription.xml) and its documentation
# folder. One library exports both; the GUID or instantiationToken picks one.
models=(
    "FlexPlate modelDescription/flexplate packaging/documentation"
    "FlexSpacecraft modelDescription/flexspacecraft packaging/documentation-flexspacecraft"
)

cargo build --release --lib -p flexplate
cargo build --release -p flexplate-packager
mkdir -p "$out"
objcopy --only-keep-debug "$target/release/libflexplate.so" "$out/FlexPlate.so.debug"
# --strip-all also drops .symtab (the dynamic symbols, the fmi2 exports, stay).
objcopy --strip-all --add-gnu-debuglink="$out/FlexPlate.so.debug" \
    "$target/release/libflexplate.so" "$out/FlexPlate.so"
libraries=(--library "$out/FlexPlate.so")
fmi3_only=()

# cross_build TRIPLE TOOL-PREFIX BUILT-FILE OUTPUT-FILE: the library for TRIPLE, stripped, into
# $out/OUTPUT-FILE. In the chroot the repository is /src and the build output /build (inside
# the cached chroot). std is built from Debian's rust-web-src for the target (-Zbuild-std,
# hence RUSTC_BOOTSTRAP); panic_unwind because every export catches panics (STYLE.md: never
# panic = "abort"). No debug info: the release profile's is for the host's benches. One codegen
# unit: the DLL is 9 % smaller (6.58 -> 6.00 MB, 1.88 MB compressed), which keeps what a Windows
# master extracts under the bound of tests/python/test_package.py.
cross_build() {
    local start=$SECONDS linker
    linker="CARGO_TARGET_$(echo "$1" | tr 'a-z-' 'A-Z_')_LINKER=$2-gcc"
    packaging/cross.sh run env RUSTC_BOOTSTRAP=1 CARGO_TARGET_DIR=/build "$linker" \
        CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 sh -ec '
            cd /src
            cargo build --locked --release --lib -p flexplate --target "$1" \
                -Zbuild-std=std,panic_unwind
            "$2-strip" --strip-all -o "/build/$4" "/build/$1/release/$3"' sh "$@"
    cp "$target/cross/root/build/$4" "$out/$4"
    echo "build_fmu.sh: $1 library in $((SECONDS - start)) s"
}

if [ "$windows" = 1 ]; then
    cross_build x86_64-pc-windows-gnu x86_64-w64-mingw32 flexplate.dll FlexPlate.dll
    libraries+=(--library "$out/FlexPlate.dll")
fi
if [ "$aarch64" = 1 ]; then
    cross_build aarch64-unknown-linux-gnu aarch64-linux-gnu libflexplate.so FlexPlate-aarch64.so
    fmi3_only+=(--library "$out/FlexPlate-aarch64.so")
fi

py="$(scripts/venv.sh | tail -n 1)"
python3 packaging/icons.py "$out/icons"
fmus=()
for model in "${models[@]}"; do
    read -r name folder docs <<<"$model"
    for version in 2 3; do
        # The files beside the binaries, staged at their paths inside the FMU.
        stage="$out/stage/$name-fmi$version"
        rm -rf "$stage"
        mkdir -p "$stage/documentation/licenses"
        cp LICENSE-MIT LICENSE-APACHE NOTICE "$stage/documentation/licenses/"
        if [ "$version" = 2 ]; then
            md="$folder/fmi2/modelDescription.xml" fmu="$out/$name.fmu" extra=()
            cp "$out/icons/$name.png" "$stage/model.png"
        else
            md="$folder/fmi3/modelDescription.xml" fmu="$out/$name-fmi3.fmu" extra=("${fmi3_only[@]}")
            mkdir -p "$stage/terminalsAndIcons"
            cp "$out/icons/$name.png" "$stage/terminalsAndIcons/icon.png"
        fi
        package() {
            "$target/release/flexplate-packager" "${libraries[@]}" "${extra[@]}" \
                --model-description "$root/$md" \
                --documentation "$root/$docs" \
                --extra "$stage" \
                --output "$fmu"
        }
        package
        "$py" packaging/reference.py stage "$fmu" "$stage"
        package
        fmus+=("$fmu")
    done
done
if [ "$cross_check" = 1 ]; then
    rm -rf "$out/cross-check"
    "$py" packaging/reference.py cross-check "$out/cross-check" "${fmus[@]}"
fi
