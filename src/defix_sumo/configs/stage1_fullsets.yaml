# Stage 1 training at the reduced scale (configs/stage1_reduced.yaml: the 20k D0 over the 48
# train routes driven seed-major with seeds 0, 1, 2; 2,000 DAgger samples a round; train with
# configs/il_reduced.yaml, 8 epochs) and evaluation on the FULL route sets: all 32 short and
# 9 long routes x seeds 0, 1, 2 (the table behind docs/results.md).
d0_samples: 20000
collect_seeds: [0, 1, 2]
dagger_rounds: 2
dagger_samples: 2000
epochs: null
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: null
eval_limit_per_set: {}
workers: 2
