#!/usr/bin/env bash
# The spacecraft SSP package in real co-simulation masters, from a fresh clone: builds the FMUs
# (packaging/build_fmu.sh; the Python ones with pythonfmu), the venv, the .ssp, and runs it in
# libcosim and in fmpy's SSP master; CSVs and plots go to results/ (examples/run_ssp.py).
# Usage: scripts/ssp.sh [--system spacecraft|wings] [--scenario slew|pulse] [--quick] ...
# (default system: spacecraft, which needs target/fmu/FlexSpacecraft.fmu; wings runs the same
# spacecraft as RigidHub + two FlexPlate instances)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
packaging/build_fmu.sh
py="$(scripts/venv.sh | tail -n 1)"
for master in libcosim fmpy; do
    MPLBACKEND=Agg "$py" examples/run_ssp.py --master "$master" --out "$root/results" "$@"
done
