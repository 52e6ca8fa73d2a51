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

# Side by side with Fast Downward's lama-first (tests/data/ipc/baseline_detail.csv,
# measured elsewhere on a loaded machine of this kind; FD is not installed
# here). Two comparisons, over the problems both solved:
#   wall:   our process wall time (parse + ground + search) against FD's
#           wall_s, its whole driver (translate + search, Python included);
#   search: our search_s against FD's search_time_s, search against search.
awk -F, '
  FNR == 1 { file++; next }
  file == 1 && $3 == "fd-lama-first" && $5 == 1 { fdWall[$1 "," $2] = $14; fdSearch[$1 "," $2] = $10 }
  file == 2 && $4 == 1 { key = $1 "," $2; if (key in fdWall) { n++; w[n] = $6; fw[n] = fdWall[key]; s[n] = $7; fs[n] = fdSearch[key]; rw[n] = $6 / fdWall[key]; slower += ($6 > fdWall[key]) } }
  function median(a, m,   i, j, x, v) {
    for (i = 1; i <= m; i++) v[i] = a[i]
    for (i = 2; i <= m; i++) { x = v[i]; j = i - 1; while (j >= 1 && v[j] > x) { v[j + 1] = v[j]; j-- } v[j + 1] = x }
    return m % 2 ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2
  }
  END {
    if (n == 0) exit
    printf "ipc.sh: against fd-lama-first on the %d problems both solve:\n", n
    printf "ipc.sh:   wall (ours parse+ground+search vs FD driver, translate+search): median %.3f s vs %.3f s, per-problem ratio median %.2f, ours slower on %d\n", median(w, n), median(fw, n), median(rw, n), slower
    printf "ipc.sh:   search vs search: median %.4f s vs %.4f s\n", median(s, n), median(fs, n)
  }' "$data/baseline_detail.csv" "$out" >&2
