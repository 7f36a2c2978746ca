#!/usr/bin/env bash
# Runs each cargo-fuzz target for a bounded time (default 60 s each) from the committed seed
# corpora. Needs cargo-fuzz (`cargo install cargo-fuzz`); on a stable toolchain the nightly
# flags it passes are allowed with RUSTC_BOOTSTRAP=1. The seeds are real FMU states: after a
# change of the state's format, regenerate them with the make_seeds this builds
# (fuzz/target/x86_64-unknown-linux-gnu/release/make_seeds) and commit fuzz/corpus/.
# FlexSpacecraft's targets (spacecraft_*) are FlexPlate's bodies with its GUID/token and table
# (fuzz/fuzz_targets/models.rs). Not part of scripts/test.sh (CI).
#   scripts/fuzz.sh [seconds] [target...]
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(deserialize_state call_sequence fmi3_call_sequence
  spacecraft_deserialize_state spacecraft_call_sequence spacecraft_fmi3_call_sequence)
export RUSTC_BOOTSTRAP=1
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
target_dir=${FUZZ_TARGET_DIR:-target}
cargo fuzz build -O --target-dir "$target_dir"
for t in "${targets[@]}"; do
  # Work on a copy: new inputs go to fuzz/artifacts/work/, the committed seeds stay small.
  work="artifacts/work/$t"
  mkdir -p "$work" "artifacts/$t"
  cp -n corpus/"$t"/* "$work"/ 2>/dev/null || true
  echo "== $t: $secs s"
  cargo fuzz run -O --target-dir "$target_dir" "$t" "$work" -- \
    -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    2>&1 | tee "artifacts/$t.log" | grep -E "^#[0-9]+.*(INITED|DONE|pulse)|stat::|ERROR|SUMMARY|crash|timeout" || true
  if grep -qE "^==[0-9]+==ERROR|panicked|deadly signal|Test unit written" "artifacts/$t.log"; then
    echo "FAIL: $t found a problem (see fuzz/artifacts/$t.log and fuzz/artifacts/$t/)"
    exit 1
  fi
done
echo "fuzz: no crash, hang or sanitizer report"
