#!/usr/bin/env bash
# Benchmark: runs `tasp solve` on every staged IPC problem and writes a CSV
# shaped like tests/data/ipc/baseline.csv, plus wall time and peak memory.
# Every plan found is checked with `tasp validate`. Figures, not a test.
#
#   tests/benchmarks/ipc.sh [-p PLANNER] [-t SECONDS] [-o OUT.csv] [-d DOMAIN]... [-b TASP]
#
# Defaults: planner gbfs, 60 s per problem, build/release/app/cli/tasp,
# all domains of tests/data/ipc except the numeric one (rejected by design).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
planner=gbfs
limit=60
out=""
tasp="$here/build/release/app/cli/tasp"
domains=()
while getopts "p:t:o:d:b:" opt; do
  case $opt in
    p) planner=$OPTARG ;;
    t) limit=$OPTARG ;;
    o) out=$OPTARG ;;
    d) domains+=("$OPTARG") ;;
    b) tasp=$OPTARG ;;
    *) sed -n '2,10p' "$0"; exit 30 ;;
  esac
done
[ -n "$out" ] || out="$here/build/bench-ipc-$planner.csv"
[ -x "$tasp" ] || { echo "ipc.sh: no tasp binary at $tasp (build the release preset first)" >&2; exit 30; }
data="$here/tests/data/ipc"
if [ ${#domains[@]} -eq 0 ]; then
  for d in "$data"/*/; do
    d=$(basename "$d")
    [ "$d" = zenotravel-numeric ] && continue
    domains+=("$d")
  done
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "domain,problem,planner,solved,plan_cost,total_wall_s,search_s,expansions,peak_mem_kb,val_ok,exit_code" > "$out"
for d in "${domains[@]}"; do
  for p in "$data/$d"/p*.pddl; do
    prob=$(basename "$p")
    start=$(date +%s.%N)
    set +e
    "$tasp" solve -q --planner "$planner" --time-limit "$limit" "$data/$d/domain.pddl" "$p" \
      --plan-file "$tmp/plan" > /dev/null 2> "$tmp/err"
    rc=$?
    set -e
    end=$(date +%s.%N)
    wall=$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.3f", b-a}')
    summary=$(grep '^tasp: status=' "$tmp/err" | tail -1 || true)
    field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$summary"; }
    solved=0; cost=""; val=""
    if [ "$rc" -eq 0 ]; then
      solved=1
      cost=$(field cost)
      if "$tasp" validate "$data/$d/domain.pddl" "$p" "$tmp/plan" > /dev/null 2>&1; then val=1; else val=0; fi
    fi
    echo "$d,$prob,tasp-$planner,$solved,$cost,$wall,$(field search_s),$(field expanded),$(field peak_mem_kb),$val,$rc" >> "$out"
    rm -f "$tmp/plan"
  done
done
echo "ipc.sh: wrote $out" >&2
awk -F, 'NR>1{n++; s+=$4; if($10=="0") bad++} END{printf "ipc.sh: %d/%d solved, %d invalid plans\n", s, n, bad+0}' "$out" >&2
