# Stage 1 at the scale that fits one 2-core session (the run behind docs/results.md):
# the full D0, fewer epochs, the first 16 of the 32 short routes and all 9 long ones.
d0_samples: 20000
collect_seeds: [0]
dagger_rounds: 2
dagger_samples: 2000
epochs: null             # from il_reduced.yaml
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: 16
workers: 2
