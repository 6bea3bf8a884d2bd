# The README's main job: one DeFIX iteration that shows the method in about ten minutes on
# 2 cores. The IL agent (models/il) is driven on 24 `train-fit` routes, its stuck-vehicle
# failures are mined into minis, one DQN policy is trained on them, the policy classifier learns
# to hand over, the policy is judged on the 8 `val` routes, and the autopilot, IL and DeFIX are
# scored on the 32 `short` and 2 `long` routes they never saw (seed 0), ending in Table II
# (docs/defix.md, "The main job").
# The loop that goes on over every kind is quick.yaml (and full.yaml at full scale).
iterations: 1
fixable_kinds: [stuck_vehicle]
il_checkpoint: models/il/best.pt  # the IL agent that brakes (docs/results.md, Table I)
train_routes: train-fit  # train less its validation routes
train_limit: 24
train_seeds: [0]
eval_sets: [short, long]
eval_seeds: [0]
eval_limit_per_set: {long: 2}  # all 32 `short` routes, the first 2 of `long`
rl: {frames: 16000, eps_anneal_frames: 8000, eval_every_frames: 8000, eval_from_frames: 8000, eval_episodes: 20}
classifier: {epochs: 4}
classifier_mini_seeds: [0, 1, 2]
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_limit: 8
accept_routes: val  # keep the new policy only if DeFIX is not worse here (stage2/acceptance.py)
accept_seeds: [0, 1, 2]  # all 8 `val` routes x 3 seeds, 24 paired starts: with 8 a verdict flipped on noise (docs/defix.md)
baselines: [autopilot, il]
workers: 2
episode: {camera_every_n: 0}
