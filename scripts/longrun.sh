#!/usr/bin/env bash
# 10^6 internal steps at constant spin (tests/plate/longrun.rs, #[ignore]d in the normal suite), in
# release, printing the Jacobi-integral drift and the resident memory.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release --test plate longrun:: -- --ignored --nocapture
