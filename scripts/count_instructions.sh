#!/usr/bin/env bash
# Instructions (valgrind callgrind, deterministic) of one whole Ω = 20 paper spin-up, of the
# step bench's internal steps (spin-up and constant spin), of one floor (product with the
# effective matrix + one pair of triangular solves) and of one refactorization, in floors: the cost measure to compare code changes by on a machine whose
# timings drift. Each count is the difference of two runs of benches/counts.rs (set-up
# excluded). Needs valgrind. Usage: scripts/count_instructions.sh [nx]   (ny = nx/2, default 8)
#
# scripts/count_instructions.sh --hil: instructions per 1 ms step of the C-API loops of
# benches/hil.rs (fe_modes(6) 8×4, the 10 s spin-up, reading every output or tip_u3 +
# root_moment_1..3) and benches/spacecraft.rs (fe_modes, two plates, the first second of the
# spin-up torque, reading every output or attitude, rates and two tips), each the difference
# of two runs (set-up excluded).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
command -v valgrind >/dev/null || { echo "needs valgrind" >&2; exit 1; }
executable() { # bench name
  cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == sys.argv[1] and m.get("executable"):
        print(m["executable"])' "$1"
}
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
total() { # command...: its instructions under callgrind
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >/dev/null 2>&1
  callgrind_annotate "$out" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}
if [[ "${1:-}" == --hil ]]; then
  hil="${HIL_BIN:-$(executable hil)}"
  spacecraft="${SPACECRAFT_BIN:-$(executable spacecraft)}"
  per_step() { # bin reading runs_a runs_b steps_per_run
    local a b
    a="$(total "$1" --profile "$2" "$3")"
    b="$(total "$1" --profile "$2" "$4")"
    echo $(((b - a) / (($4 - $3) * $5)))
  }
  for reading in all four; do
    echo "FlexPlate fe_modes(6) 8x4, 1 ms, reading $reading: $(per_step "$hil" "$reading" 1 2 10000) instructions a step"
  done
  for reading in all few; do
    echo "FlexSpacecraft fe_modes(6) two plates, 1 ms, reading $reading: $(per_step "$spacecraft" "$reading" 1 3 1000) instructions a step"
  done
  exit 0
fi
nx="${1:-8}"
bin="$(executable counts)"
count() { # workload runs
  NX="$nx" RUNS="$2" total "$bin" "$1"
}
per() { # workload runs_a runs_b: instructions per repetition
  local a b
  a="$(count "$1" "$2")"
  b="$(count "$1" "$3")"
  echo $(((b - a) / ($3 - $2)))
}
NX="$nx" RUNS=1 "$bin" whole
whole="$(per whole 1 3)"
spin="$(per spin_step 100 300)"
constant="$(per constant_step 100 300)"
floor="$(per floor 100 300)"
refactor="$(per refactor 5 15)"
python3 - "$nx" "$whole" "$spin" "$constant" "$floor" "$refactor" <<'PY'
import sys
nx, whole, spin, constant, floor, refactor = sys.argv[1], *map(int, sys.argv[2:])
print(f"{nx}x{int(nx)//2}: floor {floor/1e3:.0f}k instructions; whole spin-up {whole/1e6:.1f}M = "
      f"{whole/floor:.0f} floors; spin-up step {spin/floor:.2f} floors, constant-spin step "
      f"{constant/floor:.2f}; refactorization {refactor/floor:.1f}")
PY
