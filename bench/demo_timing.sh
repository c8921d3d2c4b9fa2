#!/usr/bin/env bash
# ./scripts/bench demo [BASELINE_REV] [PAIRS]: end-to-end wall time of ./scripts/demo for this
# checkout against the commit BASELINE_REV (default ec411fd, the code before the speed work of
# issue 37), in alternating order (baseline, this; this, baseline; ...), PAIRS pairs (default 3).
# The baseline is a git worktree under ${TREWARD_BENCH_DIR:-/tmp/treward_bench_demo}, built once
# by its own scripts/setup. Both run with TREWARD_SKIP_SETUP=1 (built workspaces), each into a
# fresh output directory there. Prints every run, then one JSON line: medians, their ratio and
# each side's final learner return (the demo is seeded: every run of a side prints the same).
# Nothing else should run on the machine meanwhile (pause other jobs with kill -STOP).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rev="${1:-ec411fd}"
pairs="${2:-3}"
work="${TREWARD_BENCH_DIR:-/tmp/treward_bench_demo}"
base="${work}/baseline_${rev}"
mkdir -p "$work"
if [ ! -d "$base" ]; then
  git -C "$root" worktree add --detach "$base" "$rev" >&2
fi
"${root}/scripts/setup" >&2
echo "bench demo: building the baseline ${rev} in ${base}" >&2
(cd "$base" && ./scripts/setup >&2)
one() {  # one SIDE ROOT TAG: prints "SIDE SECONDS RETURN"
  local out="${work}/out_$3" log="${work}/out_$3.log"
  rm -rf "$out"
  local s e
  s=$(date +%s.%N)
  (cd "$2" && TREWARD_SKIP_SETUP=1 TREWARD_DEMO_OUT="$out" ./scripts/demo > "$log" 2>&1) \
    || { echo "bench demo: $1 failed (log: $log)" >&2; exit 1; }
  e=$(date +%s.%N)
  local ret
  ret=$(grep -o "return [-0-9.]* +- [0-9.]*" "$log" | tail -n 1 | cut -d' ' -f2-4)
  echo "$1 $(awk -v a="$s" -v b="$e" 'BEGIN { printf "%.1f", b - a }') ${ret}"
}
results=()
for ((i = 1; i <= pairs; i++)); do
  if ((i % 2)); then order=(baseline this); else order=(this baseline); fi
  for side in "${order[@]}"; do
    if [ "$side" = baseline ]; then r=$(one baseline "$base" "baseline_$i"); else r=$(one this "$root" "this_$i"); fi
    read -r who secs ret_text <<< "$r"
    echo "bench demo: pair $i: ${who} ${secs} s, final return ${ret_text}" >&2
    results+=("$r")
  done
done
printf '%s\n' "${results[@]}" | /usr/bin/python3 -c '
import json, statistics, sys
rows = [l.split(None, 2) for l in sys.stdin if l.strip()]
t = {s: [float(r[1]) for r in rows if r[0] == s] for s in ("baseline", "this")}
ret = {s: next((r[2].strip() for r in rows if r[0] == s and len(r) > 2), "") for s in ("baseline", "this")}
mb, mt = statistics.median(t["baseline"]), statistics.median(t["this"])
print(json.dumps({"bench": "demo", "baseline_rev": sys.argv[1], "pairs": len(t["this"]),
                  "baseline_s": [round(x, 1) for x in t["baseline"]], "this_s": [round(x, 1) for x in t["this"]],
                  "baseline_median_s": round(mb, 1), "this_median_s": round(mt, 1), "speedup": round(mb / mt, 2),
                  "baseline_return": ret["baseline"], "this_return": ret["this"]}))' "$rev"
