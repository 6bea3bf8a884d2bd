# Stage 1 on the full route sets (the run behind docs/results.md's Table I):
# D0 = 20k autopilot samples on `train-fit` (train less its 8 validation routes), driven
# seed-major with seeds 0, 1, 2; one DAgger round in which the IL agent drives every train-fit
# route with seeds 0 and 1 (<= 4,000 disagreement samples; `dagger_rounds: 2` continues from it,
# docs/results.md says why one round was run); every round scored in closed
# loop on `val` x seeds 0, 1, 2 and the best by DS shipped; the autopilot and the selected round
# scored on all 32 short and 9 long routes x seeds 0, 1, 2 (eval_rounds: all scores every round
# there too, and peers: [cruise, sumo] adds the untrained peers, each at the cost of another
# row's evaluation).
d0_samples: 20000
train_routes: train-fit
validation_routes: val
validation_seeds: [0, 1, 2]
collect_seeds: [0, 1, 2]
moving_brake_every_n: 0
dagger_rounds: 1
dagger_samples: 4000
dagger_seeds: [0, 1]
epochs: null
eval_rounds: selected
peers: []
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: null
eval_limit_per_set: {}
workers: 2
