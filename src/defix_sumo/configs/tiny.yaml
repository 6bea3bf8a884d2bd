# The smallest loop that runs every step (the smoke tests, ~2 min on 2 cores): one iteration, the
# first `train` route (a stuck car the IL agent waits behind), one short route to evaluate on.
iterations: 1
il_checkpoint: models/il/best.pt
train_routes: train-fit  # train less its validation routes
train_limit: 1
train_seeds: [0]
eval_sets: [short]
eval_seeds: [0]
eval_limit: 1
rl: {frames: 256, frames_per_batch: 64, init_random_frames: 64, updates_per_batch: 2, eval_every_frames: 256, eval_episodes: 1, eps_anneal_frames: 128}
classifier: {epochs: 1}
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_limit: 1
accept_routes: val  # keep the new policy only if DeFIX is not worse here (stage2/acceptance.py)
accept_limit: 1
accept_min_gain: -100  # a 256-frame smoke policy: judged (accept.json), always kept
baselines: [autopilot, rl]
workers: 1
episode: {camera_every_n: 0}
