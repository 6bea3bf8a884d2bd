# Stage 1 at a scale that fits a short run on 2 cores: the full 20k D0 on `train-fit` (seeds
# 0, 1, 2, seed-major; standstill "brake" frames thinned one in 20, drive-offs after a stop
# sampled every 2nd step; stage1/collect.py), 2,000 DAgger samples a round (seed 0), every
# round scored on `val` x seed 0, the selected round and the baselines on the first 8 short and
# 2 long routes x 3 seeds. Train with configs/il_reduced.yaml (8 epochs).
d0_samples: 20000
train_routes: train-fit
validation_routes: val
validation_seeds: [0]
collect_seeds: [0, 1, 2]
moving_brake_every_n: 0
dagger_rounds: 2
dagger_samples: 2000
dagger_seeds: [0]
epochs: null
eval_rounds: selected
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: 8
eval_limit_per_set: {long: 2}
workers: 2
