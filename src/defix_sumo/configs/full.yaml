# The paper's scale: full route sets, 3 evaluation seeds, up to 6 iterations (one failure kind
# tried per iteration; the loop stops when every mined kind has been tried), every baseline row
# of Table II. Each new policy is kept only if its paired mean DS change is not negative on
# either validation shape: `val` (8 routes x 12 seeds, 96 paired starts) and `val-long` (9
# routes of `long`'s shape x 8 seeds, 72 starts), enough that a policy costing 5 DS falls 2
# standard errors below level on either (docs/defix.md, "The loop": "Both shapes of
# validation route"). A run that tries every mined kind takes about 2 h 35 min on 2 cores;
# `loop --from SHIPPED` goes on from a shipped iteration (docs/defix.md, "Today's
# `full.yaml`").
iterations: 6
il_checkpoint: models/il/best.pt  # the IL agent that brakes (docs/results.md, Table I)
train_routes: train-fit  # train less its validation routes
train_seeds: [0]
eval_sets: [short, long]
eval_seeds: [0, 1, 2]
rl: {}                     # configs/rl.yaml as shipped
rl_by_kind:                # the runner's policy sees red lights and is paid to brake for them (docs/results.md)
  red_light_runner: {grid_channels: [vehicles, light_red], reward: {brake_hazard_min_speed_mps: 0.5}}
site_minis: {jaywalker: 12}  # each mined walker also at 12 other junctions of train-fit (docs/results.md)
classifier: {class_weighting: false}  # no loss weights: rare classes stop taking the wheel where they do not belong (docs/defix.md)
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_seeds: [0]
accept_routes: val  # keep each new policy only if DeFIX is not worse here (stage2/acceptance.py)
accept_seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
accept_long_routes: val-long
accept_long_seeds: [0, 1, 2, 3, 4, 5, 6, 7]
accept_margin_se: 0  # no slack: a policy that brings no gain on validation is not kept (docs/defix.md)
baselines: [autopilot, cruise, sumo, overtaker, il, rl]
workers: 2
episode: {camera_every_n: 0}
