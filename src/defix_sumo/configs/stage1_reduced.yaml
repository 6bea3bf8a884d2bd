# Stage 1 at the scale that fits one 2-core session (the run behind docs/results.md):
# the full 20k D0, 6 epochs (configs/il_reduced.yaml), 1,000 DAgger samples a round, and the
# first 8 short and 2 long routes x 3 seeds for evaluation.
d0_samples: 20000
collect_seeds: [0]
dagger_rounds: 2
dagger_samples: 1000
epochs: null
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: 8
eval_limit_per_set: {long: 2}
workers: 2
