# Every kind at a small scale: the DeFIX loop from the shipped IL model on a subset, going on until
# every failure kind it mines has been tried (at most 6 iterations: one per scenario kind), ending
# with Table II (docs/defix.md, "The quick loop", for its time). Train failures come from the
# first 12 `train-fit` routes; DeFIX and the baselines are scored on the first 8 `short` and 2
# `long` routes.
iterations: 6
il_checkpoint: models/il/best.pt  # the IL agent that brakes (docs/results.md, Table I)
train_routes: train-fit  # train less its validation routes
train_limit: 12
train_seeds: [0]
eval_sets: [short, long]
eval_seeds: [0]
eval_limit: 8
eval_limit_per_set: {long: 2}
rl: {frames: 16000, eps_anneal_frames: 8000, eval_every_frames: 8000, eval_episodes: 10}
classifier: {epochs: 4}
classifier_mini_seeds: [0, 1, 2]
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_limit: 8
accept_routes: val  # keep the new policy only if DeFIX is not worse here (stage2/acceptance.py)
accept_seeds: [0, 1, 2]  # all 8 `val` routes x 3 seeds: 24 paired starts, not 4
baselines: [autopilot, il, rl]
workers: 2
episode: {camera_every_n: 0}
