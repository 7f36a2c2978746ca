#!/usr/bin/env bash
# README command 2: every test. Rust formatting, clippy (warnings denied), the Rust test suite,
# the packaged FMUs with Linux and Windows binaries, the Windows binary's C API harness under
# Wine (scripts/windows_test.sh), the Python venv and the fmpy/pytest suite (tests/python).
# Fails on any failure. FLEXPLATE_WINDOWS=0 packages and tests the Linux binary only (the
# Windows route needs root and about 15 min on a fresh machine, 1-2 min once cached);
# FLEXPLATE_AARCH64=1 adds the aarch64 Linux binary to the FMI 3 FMU and its qemu-user test
# (another whole cross build, so not by default).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
step() { printf '\n==> %s\n' "$*"; }
step "cargo fmt --check"
cargo fmt --all --check
step "cargo clippy --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
step "cargo test"
cargo test --workspace
if [ "${FLEXPLATE_WINDOWS:-1}" = 0 ]; then
    step "packaging/build_fmu.sh (Linux only: FLEXPLATE_WINDOWS=0)"
    packaging/build_fmu.sh
else
    cross=(--windows)
    if [ "${FLEXPLATE_AARCH64:-0}" = 1 ]; then cross+=(--aarch64); fi
    step "packaging/build_fmu.sh ${cross[*]}"
    packaging/build_fmu.sh "${cross[@]}"
    step "scripts/windows_test.sh"
    scripts/windows_test.sh
fi
step "python venv"
py="$(scripts/venv.sh | tail -n 1)"
step "pytest tests/python"
MPLBACKEND=Agg "$py" -m pytest tests/python -q
