#!/usr/bin/env bash
# before_after_families.sh OLD_TASP NEW_TASP GEN OUT_DIR
# Before/after on generated family members, one generator (GEN, the new
# one) for both builds, alternating old and new on each member so both see
# the same load. Prints per run: exit code, wall seconds (load, plan and the
# independent check), actions, task plans, refinement attempts (explanation
# re-runs left out), learned facts. "hold" members have the eraser on a
# table, an empty chest (the old loader wants a chest for the domain's
# open-drawer) and doors opened holding the eraser, with task_planner astar.
# A benchmark: it asserts nothing (issue 13).
set -u
OLD=$1 NEW=$2 GEN=$3 OUT=$4
mkdir -p "$OUT"
row() { # name dir seed
  local name=$1 d=$2 s=$3
  for b in old new; do
    local bin=$OLD; [ $b = new ] && bin=$NEW
    local t0=$(date +%s.%N)
    $bin plan $d/project.yaml --seed $s --out $d/$b > $d/$b.txt 2>&1; local rc=$?
    local t1=$(date +%s.%N)
    local info=$(python3 - "$d/$b" <<'PY'
import json,sys
try:
  L=json.load(open(sys.argv[1]+'/log.json'))
  P=json.load(open(sys.argv[1]+'/plan.json')) if __import__('os').path.exists(sys.argv[1]+'/plan.json') else {}
  n=len(P.get('actions',[])) if P else '-'
  att=sum(1 for a in L['attempts'] if not a.get('explanation'))
  print(n, len(L['task_plans']), att, ';'.join(sorted(set(l['fact'] for l in L['learned']))) or '-')
except Exception as e: print('- - - -')
PY
)
    printf "%s %s rc=%d wall=%.2f %s\n" "$name" $b $rc $(echo "$t1 - $t0" | bc) "$info"
  done
}
for g in "2 1" "2 2" "3 1"; do set -- $g; for s in 1 2 3; do
  for v in std hold; do
    d=$OUT/$v-$1x$2-$s; rm -rf $d
    if [ $v = std ]; then $GEN spot-rooms $d --columns $1 --rows $2 --seed $s >/dev/null
    else $GEN spot-rooms $d --columns $1 --rows $2 --seed $s --eraser-on-table --open-doors-holding --empty-chest >/dev/null
         sed -i 's/task_planner: eager-gbfs/task_planner: astar/' $d/project.yaml; fi
    row "$v-$1x$2-s$s" $d $s
  done
done; done
for o in one two aside; do for s in 1 2 3; do
  d=$OUT/table-$o-$s; rm -rf $d; $GEN tabletop $d --obstacles $o --seed $s >/dev/null
  row "table-$o-s$s" $d $s
done; done
