#!/usr/bin/env bash
# Instructions (valgrind callgrind, deterministic) of one whole Ω = 20 paper spin-up, of the
# step bench's internal steps (spin-up and constant spin), of one floor (product with the
# effective matrix + one pair of triangular solves) and of one refactorization, in floors: the cost measure to compare code changes by on a machine whose
# timings drift. Each count is the difference of two runs of benches/counts.rs (set-up
# excluded). Needs valgrind. Usage: scripts/count_instructions.sh [nx]   (ny = nx/2, default 8)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
nx="${1:-8}"
command -v valgrind >/dev/null || { echo "needs valgrind" >&2; exit 1; }
bin="$(cargo bench --bench counts --no-run --message-format=json 2>/dev/null |
  python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "counts" and m.get("executable"):
        print(m["executable"])')"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
count() { # workload runs
  NX="$nx" RUNS="$2" valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "$1" >/dev/null 2>&1
  callgrind_annotate "$out" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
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
