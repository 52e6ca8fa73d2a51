#!/usr/bin/env bash
# Benchmark: the task planners on the generated families of our own
# (tests/families: courier, lights, vault, pancakes), tuning or report split.
# Writes one CSV row per (planner, problem), checks every plan with
# `tasp validate`, and prints a Markdown table of coverage and time per
# planner. Figures, not a test.
#
#   tests/benchmarks/families.sh [-s tuning|report] [-p "PLANNER ..."] [-t SECONDS]
#                                [-m MIB] [-o OUT.csv] [-b TASP] [-g FAMILY_GEN]
#   tests/benchmarks/families.sh -x -o RESULTS.csv [-t SECONDS]
#       (only the table, from rows written before, e.g. one planner at a time)
#
# Defaults: the report split, every registered planner (`tasp solve
# --list-planners`), 60 s and 4096 MiB per run, build/release binaries.
# Times are process wall times of `tasp solve` (parse + ground + search);
# anytime runs until it proves its plan optimal or the limit.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
split=report
planners=""
limit=60
memory=4096
out=""
tableOnly=0
tasp="$here/build/release/app/cli/tasp"
gen="$here/build/release/tests/families/family_gen"
while getopts "s:p:t:m:o:b:g:x" opt; do
  case $opt in
    s) split=$OPTARG ;;
    p) planners=$OPTARG ;;
    t) limit=$OPTARG ;;
    m) memory=$OPTARG ;;
    o) out=$OPTARG ;;
    b) tasp=$OPTARG ;;
    g) gen=$OPTARG ;;
    x) tableOnly=1 ;;
    *) sed -n '2,16p' "$0"; exit 30 ;;
  esac
done
[ -n "$out" ] || out="$here/build/bench-families-$split.csv"

# The table: coverage per family and in all, the median wall time over the
# problems solved, and the mean with every unsolved problem counted at the
# limit (so a planner that solves more is not rewarded for skipping hard ones).
table() {
  awk -F, -v limit="$limit" '
    NR == 1 || $1 == "family" { next }
    {
      pl = $3; fam = $1
      if (!(pl in seen)) { seen[pl] = 1; order[++np] = pl }
      if (!(fam in fseen)) { fseen[fam] = 1; forder[++nf] = fam }
      n[pl, fam]++; tot[pl]++
      if ($4 == 1) { s[pl, fam]++; st[pl]++; t[pl, st[pl]] = $7; sum[pl] += $7 }
      else sum[pl] += limit
      if ($11 == "0") bad[pl]++
    }
    END {
      printf "\n%d s per problem\n\n| planner |", limit
      for (j = 1; j <= nf; j++) printf " %s |", forder[j]
      printf " total | median s (solved) | mean s (unsolved = %d) | invalid plans |\n|---|", limit
      for (j = 1; j <= nf; j++) printf "---|"
      printf "---|---|---|---|\n"
      for (i = 1; i <= np; i++) {
        pl = order[i]; printf "| `%s` |", pl
        for (j = 1; j <= nf; j++) printf " %d/%d |", s[pl, forder[j]], n[pl, forder[j]]
        m = st[pl]
        for (a = 1; a <= m; a++) v[a] = t[pl, a]
        for (a = 2; a <= m; a++) { x = v[a]; b = a - 1; while (b >= 1 && v[b] > x) { v[b + 1] = v[b]; b-- } v[b + 1] = x }
        med = m == 0 ? "-" : (m % 2 ? sprintf("%.2f", v[(m + 1) / 2]) : sprintf("%.2f", (v[m / 2] + v[m / 2 + 1]) / 2))
        printf " %d/%d | %s | %.2f | %d |\n", st[pl], tot[pl], med, sum[pl] / tot[pl], bad[pl]
      }
    }' "$out"
}

if [ "$tableOnly" -eq 1 ]; then
  [ -f "$out" ] || { echo "families.sh: no results at $out" >&2; exit 30; }
  table
  exit 0
fi

[ -x "$tasp" ] || { echo "families.sh: no tasp binary at $tasp (build the release preset)" >&2; exit 30; }
[ -x "$gen" ] || { echo "families.sh: no family_gen at $gen (build target family_gen)" >&2; exit 30; }
if [ -z "$planners" ]; then
  planners=$("$tasp" solve --list-planners --markdown | sed -n 's/^| `\([^`]*\)`.*/\1/p' | tr '\n' ' ')
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$gen" --split "$split" --out "$tmp/set"
echo "family,problem,planner,solved,plan_cost,plan_length,total_wall_s,search_s,expansions,peak_mem_kb,val_ok,exit_code" > "$out"
for planner in $planners; do
  for dir in "$tmp/set"/*/; do
    family=$(basename "$dir")
    for p in "$dir"*.pddl; do
      prob=$(basename "$p" .pddl)
      [ "$prob" = domain ] && continue
      start=$(date +%s.%N)
      set +e
      "$tasp" solve -q --planner "$planner" --time-limit "$limit" --memory-limit "$memory" \
        "$dir/domain.pddl" "$p" --plan-file "$tmp/plan" > /dev/null 2> "$tmp/err"
      rc=$?
      set -e
      end=$(date +%s.%N)
      wall=$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.3f", b-a}')
      summary=$(grep '^tasp: status=' "$tmp/err" | tail -1 || true)
      field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$summary"; }
      solved=0; cost=""; length=""; val=""
      if [ "$rc" -eq 0 ]; then
        solved=1
        cost=$(field cost)
        length=$(field length)
        if "$tasp" validate "$dir/domain.pddl" "$p" "$tmp/plan" > /dev/null 2>&1; then val=1; else val=0; fi
      fi
      echo "$family,$prob,$planner,$solved,$cost,$length,$wall,$(field search_s),$(field expanded),$(field peak_mem_kb),$val,$rc" >> "$out"
      rm -f "$tmp/plan"
    done
  done
  echo "families.sh: $planner done" >&2
done
echo "families.sh: wrote $out ($split split)" >&2
table
