# Stage 1 as it made models/il: the 20k D0 on `train-fit` (autopilot, seeds 0, 1, 2,
# seed-major; standstill "brake" frames thinned one in 20, drive-offs after a stop sampled every
# 2nd step; stage1/collect.py), then three training seeds, each with its own DAgger chain in
# Ross et al.'s form (the IL agent keeps the wheel, the autopilot labels every 10th step),
# every round of every seed driven on `val` x seeds 0, 1, 2 (the autopilot beside them), the
# final epoch of each training standing for its round (open-loop F1 selects nothing); the best
# round by mean validation DS is shipped, and every round (its best training seed on `val`) is
# scored on `short` and `long` x 3 seeds beside the autopilot. Train with configs/il.yaml
# (12 epochs).
d0_samples: 20000
train_routes: train-fit
validation_routes: val
validation_seeds: [0, 1, 2]
validation_reference: true
collect_seeds: [0, 1, 2]
moving_brake_every_n: 0
train_seeds: [0, 1, 2]
dagger_mode: label
dagger_rounds: 1
dagger_samples: 10000
dagger_seeds: [0]
round_checkpoint: last
epochs: null
eval_rounds: all
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: null
peers: []
workers: 2
