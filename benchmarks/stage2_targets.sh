#!/usr/bin/env bash
# Stage 2 targets (issue 11): mine the IL agent's failures, train one DQN per failure kind on the
# `train` routes' mini-scenarios, evaluate greedily on the mini-scenarios mined from `short` and
# `long` (never trained on), beside the IL agent and the autopilot, and drive whole routes with
# the RL policy alone. Every step is a verb of `python -m defix_sumo`; each resumes when rerun.
#
#   bash benchmarks/stage2_targets.sh OUT [EVAL_SHORT EVAL_LONG]
#
# EVAL_SHORT / EVAL_LONG: existing evaluations of models/il_d2 on short / long (seeds 0-2) to
# mine; by default they are run here (about 25 min on 2 cores). Summary:
#   python benchmarks/stage2_table.py OUT
set -euo pipefail
OUT=${1:?usage: stage2_targets.sh OUT [EVAL_SHORT EVAL_LONG]}
IL=models/il_d2/best.pt
W=${WORKERS:-2}
SEEDS20=$(python -c "print(','.join(map(str, range(20))))")
RL_SEEDS=${RL_SEEDS:-0 1 2}
run() { echo "+ $*" >&2; python -m defix_sumo "$@"; }

run evaluate --agent il --checkpoint $IL --routes train --seeds 0 --workers $W --out $OUT/eval/train_il
EVAL_SHORT=${2:-$OUT/eval/short_il}
EVAL_LONG=${3:-$OUT/eval/long_il}
[ -n "${2:-}" ] || run evaluate --agent il --checkpoint $IL --routes short --seeds 0,1,2 --workers $W --out $EVAL_SHORT
[ -n "${3:-}" ] || run evaluate --agent il --checkpoint $IL --routes long --seeds 0,1,2 --workers $W --out $EVAL_LONG

for kind in stuck_vehicle static_obstacle red_light_runner; do
  run mine --runs $OUT/eval/train_il --out $OUT/mined/train/$kind --scenario-kind $kind
  run mine --runs $EVAL_SHORT --out $OUT/mined/short/$kind --scenario-kind $kind
  run mine --runs $EVAL_LONG --out $OUT/mined/long/$kind --scenario-kind $kind
done

heldout() {  # heldout NAME AGENT_ARGS... : greedy success on the held-out minis, 20 seeds each
  local name=$1; shift
  for set in short long; do
    run evaluate "$@" --routes $OUT/mined/$set/$kind --seeds $SEEDS20 --workers $W --no-log \
      --out $OUT/heldout/$kind/$name/$set
  done
}

for kind in stuck_vehicle static_obstacle red_light_runner; do
  seeds=$RL_SEEDS
  [ $kind = stuck_vehicle ] || seeds=0
  for s in $seeds; do
    run train-rl --scenarios $OUT/mined/train/$kind --out $OUT/lib/${kind}_s$s --seed $s --workers $W
    heldout rl_s$s --agent rl --library $OUT/lib --policy ${kind}_s$s
  done
  heldout il --agent il --checkpoint $IL
  heldout autopilot --agent autopilot
done

# the paper's "RL agent alone" row: the first stuck-vehicle policy drives whole routes
run evaluate --agent rl --library $OUT/lib --policy stuck_vehicle_s0 --routes short --seeds 0,1,2 \
  --workers $W --no-log --out $OUT/rl_alone/short
python benchmarks/stage2_table.py $OUT
