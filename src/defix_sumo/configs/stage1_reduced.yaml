# Stage 1 at the scale that fits one 2-core session (the run behind docs/results.md):
# the full 20k D0 (the train routes driven seed-major with seeds 0, 1, 2 until 20k samples are
# stored: standstill "brake" frames are thinned one in 20, drive-offs after a stop are sampled
# every 2nd step; pipeline/collect.py), 8 epochs (configs/il_reduced.yaml), 2,000 DAgger
# samples a round (the paper's ~2k), and the first 8 short and 2 long routes x 3 seeds for
# evaluation.
d0_samples: 20000
collect_seeds: [0, 1, 2]
dagger_rounds: 2
dagger_samples: 2000
epochs: null
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: 8
eval_limit_per_set: {long: 2}
workers: 2
