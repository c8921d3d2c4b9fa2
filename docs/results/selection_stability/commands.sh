#!/usr/bin/env bash
# selection stability on the shipped and the second bag of every task, measured and preferred
export PATH=bin6:/usr/bin:$PATH LD_LIBRARY_PATH=bin6
cd /work/main
for t in half_cheetah hopper walker2d ant; do
  case $t in half_cheetah) b1=data/half_cheetah_demo.bag;; *) b1=${t}_demo.bag;; esac
  b2=${t}_seed2000.bag
  /usr/bin/python3 - config/tasks/$t.yaml sel3/${t}_prefer.yaml <<'PY'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1])); d['selection'].setdefault('bootstrap', {})['prefer'] = True
yaml.safe_dump(d, open(sys.argv[2], 'w'), sort_keys=False)
PY
  for bag in $b1 $b2; do
    tag=$( [ $bag = $b1 ] && echo shipped || echo second )
    for v in measure prefer; do
      cfg=config/tasks/$t.yaml; [ $v = prefer ] && cfg=sel3/${t}_prefer.yaml
      [ -f sel3/${t}_${tag}_${v}.yaml ] && continue
      echo "== $t $tag $v $(date -u +%T)"
      nice -n 5 treward select --bag $bag --task $t --config $cfg --out sel3/${t}_${tag}_${v}.yaml 2>&1 | grep -E "bootstrap|frequency|warning|dropped|F = " 
    done
  done
done
echo done $(date -u +%T)
# 2026-12-24: with robot.health.demos: drop (the shipped Walker2d task file since then), the
# demos in which the walker falls are left out before the selection:
#   treward select --bag bags/walker2d_demo.bag --task walker2d --out walker2d_shipped_drop_unhealthy.yaml
#   treward select --bag bags/walker2d_seed2000.bag --task walker2d --out walker2d_second_drop_unhealthy.yaml
