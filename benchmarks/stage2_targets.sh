#!/usr/bin/env bash
# Stage 2 per kind: mine the IL agent's failures, train one DQN per failure kind and training
# seed on the `train` routes' mini-scenarios, evaluate each greedily on the minis mined from
# `short` and `long` (never trained on), and replay every held-out start with hindsight plans
# for the ceiling (benchmarks/pass_ceiling.py). Every step is a verb of `python -m defix_sumo`
# or a benchmark script; each resumes when rerun (finished outputs are kept).
#
#   bash benchmarks/stage2_targets.sh OUT EVAL_TRAIN EVAL_SHORT EVAL_LONG
#
# EVAL_*: `evaluate` runs of the IL agent ($IL, default models/il/best.pt) with logs, on
# `train` (seed 0) and on `short` / `long` (seeds 0-2, the Table I runs). Table:
#   python benchmarks/kind_table.py OUT/ceiling OUT/eval
# RL_CONFIG=FILE trains with that config instead of configs/rl.yaml; MINIS=DIR and CEILING=DIR
# share another OUT's minis and ceilings, so two recipes are compared on the same starts.
set -euo pipefail
OUT=${1:?usage: stage2_targets.sh OUT EVAL_TRAIN EVAL_SHORT EVAL_LONG}
declare -A EVALS=([train]=${2:?EVAL_TRAIN} [short]=${3:?EVAL_SHORT} [long]=${4:?EVAL_LONG})
IL=${IL:-models/il/best.pt}
W=${WORKERS:-2}
KINDS=${KINDS:-stuck_vehicle static_obstacle red_light_runner jaywalker}
RL_SEEDS=${RL_SEEDS:-0 1 2}
MINI_SEEDS=${MINI_SEEDS:-0..9}   # evaluated starts per held-out mini
MINIS=${MINIS:-$OUT/minis}
CEILING=${CEILING:-$OUT/ceiling}
run() { echo "+ $*" >&2; python -m defix_sumo "$@"; }
# a held-out set where the IL agent never failed this way has no minis: nothing to score there
has_minis() { compgen -G "$MINIS/$1/$2/*.rou.xml" > /dev/null || { echo "no $2 minis in $1" >&2; false; }; }

for kind in $KINDS; do
  for set in train short long; do
    [ -d $MINIS/$set/$kind ] || run mine --runs ${EVALS[$set]} --out $MINIS/$set/$kind --scenario-kind $kind
  done
done

for kind in $KINDS; do
  for s in $RL_SEEDS; do
    run train-rl --scenarios $MINIS/train/$kind --out $OUT/lib/${kind}_s$s --seed $s --il-checkpoint $IL \
      ${RL_CONFIG:+--config $RL_CONFIG}
    for set in short long; do
      has_minis $set $kind || continue
      [ -f $OUT/eval/$set/${kind}_s$s/summary.json ] || run evaluate --agent rl --library $OUT/lib \
        --policy ${kind}_s$s --routes $MINIS/$set/$kind --seeds $MINI_SEEDS --workers $W --no-log \
        --out $OUT/eval/$set/${kind}_s$s
    done
  done
  for set in short long; do
    has_minis $set $kind || continue
    n=$(python -c "import sys; a, b = sys.argv[1].split('..'); print(int(b) - int(a) + 1)" $MINI_SEEDS)
    [ -f $CEILING/${set}_$kind.json ] || python benchmarks/pass_ceiling.py $MINIS/$set/$kind \
      --seeds $n --max-wait 24 --workers $W --out $CEILING/${set}_$kind.json
  done
done
python benchmarks/kind_table.py $CEILING $OUT/eval --kinds $KINDS --seeds $RL_SEEDS
