#!/usr/bin/env bash
# Builds the release library and two C lifecycle drivers (dlopen like an importer):
# scripts/leakcheck.c (FMI 2.0, GUID from modelDescription/flexplate/fmi2/modelDescription.xml)
# and scripts/leakcheck3.c (FMI 3.0 Co-Simulation, instantiationToken from
# modelDescription/flexplate/fmi3/modelDescription.xml), and runs each under valgrind memcheck:
# any leak or invalid access fails. Both run FlexSpacecraft's cycles too (its descriptions' GUID and
# instantiationToken). Not part of scripts/test.sh (CI): valgrind takes minutes.
#   scripts/leakcheck.sh [cycles]    (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=${1:-3}
target=${CARGO_TARGET_DIR:-target}
cargo build --release --lib
out="$target/leakcheck"
mkdir -p "$out"
so="$target/release/libflexplate.so"
status=0
for v in 2 3 2-spacecraft 3-spacecraft; do
  if [ "$v" = 2 ]; then
    driver=leakcheck; md=modelDescription/flexplate/fmi2/modelDescription.xml
  elif [ "$v" = 2-spacecraft ]; then
    driver=leakcheck; md=modelDescription/flexspacecraft/fmi2/modelDescription.xml
  elif [ "$v" = 3-spacecraft ]; then
    driver=leakcheck3; md=modelDescription/flexspacecraft/fmi3/modelDescription.xml
  else
    driver=leakcheck3; md=modelDescription/flexplate/fmi3/modelDescription.xml
  fi
  gcc -std=c11 -D_GNU_SOURCE -O1 -g -Wall -Wextra -Werror -o "$out/$driver" "scripts/$driver.c" -ldl -lm
  # A plain run first: a failed expectation shows without valgrind's noise.
  "$out/$driver" "$so" "$md" 1 > "$out/plain$v.log" || status=1
  grep -v '^value ' "$out/plain$v.log" || true
  s=0
  valgrind --leak-check=full --show-leak-kinds=definite,indirect,possible \
    --errors-for-leak-kinds=definite,indirect,possible --error-exitcode=1 --track-origins=yes \
    "$out/$driver" "$so" "$md" "$cycles" > "$out/valgrind$v.log" 2>&1 || s=$?
  label="FMI ${v%%-*}.0${v#[23]}"   # "FMI 3.0", "FMI 3.0-spacecraft"
  echo "== $label ($driver, $cycles cycles):"
  grep -E "leakcheck3?:|ERROR SUMMARY|definitely|indirectly|possibly|still reachable|in use at exit|All heap" \
    "$out/valgrind$v.log" || true
  if [ "$s" -eq 0 ]; then
    echo "leakcheck: $label valgrind clean"
  else
    echo "leakcheck: $label FAILED (see $out/valgrind$v.log)"
    status=1
  fi
done
exit "$status"
