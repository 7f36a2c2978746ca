#!/usr/bin/env bash
# Builds the release library and packages target/fmu/FlexPlate.fmu (FMI 2.0) and
# target/fmu/FlexPlate-fmi3.fmu (FMI 3.0) around the same stripped library, which exports both
# APIs (see packaging/packager), and FlexSpacecraft.fmu / FlexSpacecraft-fmi3.fmu around it too
# (the library exports both models; the GUID or instantiationToken picks one).
# Honours CARGO_TARGET_DIR. Usage: packaging/build_fmu.sh
#
# The FMU ships the library stripped: the release profile keeps debug info for the benches and
# scripts/count_instructions.sh, and it would make the FMU 2x and the .so 5x larger, all of
# which every master extracts before the first step. The debug info goes to
# target/fmu/FlexPlate.so.debug, which the shipped library names in its .gnu_debuglink (gdb
# finds it beside the library, or by build id under /usr/lib/debug/.build-id/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
out="$target/fmu"

cargo build --release --lib -p flexplate
cargo build --release -p flexplate-packager
mkdir -p "$out"
objcopy --only-keep-debug "$target/release/libflexplate.so" "$out/FlexPlate.so.debug"
# --strip-all also drops .symtab (the dynamic symbols, the fmi2 exports, stay).
objcopy --strip-all --add-gnu-debuglink="$out/FlexPlate.so.debug" \
    "$target/release/libflexplate.so" "$out/FlexPlate.so"
"$target/release/flexplate-packager" \
    --library "$out/FlexPlate.so" \
    --model-description "$root/modelDescription/modelDescription.xml" \
    --documentation "$root/packaging/documentation" \
    --output "$out/FlexPlate.fmu"
"$target/release/flexplate-packager" \
    --library "$out/FlexPlate.so" \
    --model-description "$root/modelDescription/fmi3/modelDescription.xml" \
    --documentation "$root/packaging/documentation" \
    --output "$out/FlexPlate-fmi3.fmu"
# FlexSpacecraft: the same library, named FlexSpacecraft.so by the packager (its modelIdentifier).
for fmi in "" fmi3; do
    "$target/release/flexplate-packager" \
        --library "$out/FlexPlate.so" \
        --model-description "$root/modelDescription/flexspacecraft/${fmi:+$fmi/}modelDescription.xml" \
        --documentation "$root/packaging/documentation-flexspacecraft" \
        --output "$out/FlexSpacecraft${fmi:+-$fmi}.fmu"
done
