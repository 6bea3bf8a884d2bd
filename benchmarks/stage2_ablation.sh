#!/usr/bin/env bash
# n-step return, dueling head, the grid encoder and checkpoint selection, measured: one
# stuck-vehicle policy per variant, the same budget as configs/rl.yaml, greedy success on the
# held-out `short` stuck-vehicle minis; and the scripted `overtaker` oracle on the same held-out
# minis (the ceiling of a scripted fix). Needs the mined mini-scenarios of
# benchmarks/stage2_targets.sh OUT.
#
#   bash benchmarks/stage2_ablation.sh OUT                       # overtaker + n1 + dueling
#   SKIP_ORACLE=1 ABLATIONS="cnn32" SEED=1 bash benchmarks/stage2_ablation.sh OUT
#   SKIP_ORACLE=1 ABLATIONS="rl_yaml" SEED=2 bash benchmarks/stage2_ablation.sh OUT  # rl.yaml as shipped
set -euo pipefail
OUT=${1:?usage: stage2_ablation.sh OUT}
W=${WORKERS:-2}
SEEDS20=$(python -c "print(','.join(map(str, range(20))))")
run() { echo "+ $*" >&2; python -m defix_sumo "$@"; }
for set in short long; do
  [ "${SKIP_ORACLE:-0}" = 1 ] && break
  run evaluate --agent overtaker --routes $OUT/minis/$set/stuck_vehicle --seeds $SEEDS20 --workers $W \
    --no-log --out $OUT/heldout/stuck_vehicle/overtaker/$set
done
[ "${SKIP_ABLATION:-0}" = 1 ] && exit 0
mkdir -p $OUT/ablation
SEED=${SEED:-0}
ABLATIONS=${ABLATIONS:-n1 dueling}
# every variant spells out what it changes from the configs/rl.yaml it was measured against:
# n1 and dueling against the earlier config (the flat 16x16 grid, 20 evaluation episodes),
# cnn32 against the seventh's (the grid encoder, 20 evaluation episodes); configs/rl.yaml
# itself is now cnn32 with 60 evaluation episodes (docs/results.md)
G16="vehicle_grid: 16, grid_encoder: 0, eval_episodes: 20, buffer_size: 200000"
for variant in "n1:{n_steps: 1, $G16}" "dueling:{dueling: true, $G16}" "g16:{$G16}" \
  "cnn32:{eval_episodes: 20}" "rl_yaml:{}"; do
  name=${variant%%:*}
  case " $ABLATIONS " in *" $name "*) ;; *) continue ;; esac
  [ "$SEED" = 0 ] || name=${name}_s$SEED
  cfg=$OUT/ablation/$name.yaml
  python - "$cfg" "${variant#*:}" <<'PY'
import sys, yaml
from pathlib import Path
base = yaml.safe_load(Path("src/defix_sumo/configs/rl.yaml").read_text())
base.update(yaml.safe_load(sys.argv[2]))
Path(sys.argv[1]).write_text(yaml.safe_dump(base))
PY
  run train-rl --scenarios $OUT/minis/train/stuck_vehicle --out $OUT/ablation_lib/$name --seed $SEED \
    --workers $W --config $cfg
  for set in short long; do
    run evaluate --agent rl --library $OUT/ablation_lib --policy $name \
      --routes $OUT/minis/$set/stuck_vehicle --seeds $SEEDS20 --workers $W --no-log \
      --out $OUT/heldout/stuck_vehicle/ablation_$name/$set
  done
done
