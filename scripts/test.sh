#!/usr/bin/env bash
# README command 2: every test. Rust formatting, clippy (warnings denied), the Rust test suite,
# the packaged FMUs with Linux and Windows binaries, the Windows binary's C API harness under
# Wine (scripts/windows_test.sh), the Python venv and the fmpy/pytest suite (tests/python).
# Fails on any failure.
#
# The Windows route (packaging/cross.sh's Debian chroot: debootstrap, chroot and mount, so root;
# about 15 min on a fresh machine, 1-2 min once cached) follows FLEXPLATE_WINDOWS: 1 runs it,
# 0 packages and tests the Linux binary only, unset runs it as root (CI) and skips it otherwise
# with one line saying so. FLEXPLATE_AARCH64=1 adds the aarch64 Linux binary to the FMI 3 FMU and
# its qemu-user test (another whole cross build, so not by default; it rides on the same route).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
step() { printf '\n==> %s\n' "$*"; }
windows="${FLEXPLATE_WINDOWS:-}"
if [ -z "$windows" ]; then
    if [ "$(id -u)" = 0 ]; then
        windows=1
    else
        windows=0
        echo "test.sh: Windows route skipped (not root; packaging/cross.sh needs root for its chroot): run it with 'sudo scripts/test.sh' or FLEXPLATE_WINDOWS=1 as root"
    fi
fi
step "cargo fmt --check"
cargo fmt --all --check
step "cargo clippy --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
step "cargo test"
cargo test --workspace
if [ "$windows" = 0 ]; then
    step "packaging/build_fmu.sh (Linux only)"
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
