# The paper's scale: full route sets, 3 evaluation seeds, up to 6 iterations (one failure kind
# tried per iteration, each policy kept only if DeFIX is not worse on `val`; the loop stops
# when every mined kind has been tried), every baseline row of Table II. Four iterations
# (`--iterations 4`) and the baselines took 2 h 10 min on 2 cores, each iteration 23-29 min
# (2026-12-18, docs/benchmarks.md, "The DeFIX loop"; models/defix is that run's agent).
iterations: 6
il_checkpoint: models/il/best.pt  # the IL agent that brakes (docs/results.md, Table I)
train_routes: train-fit  # train less its validation routes
train_seeds: [0]
eval_sets: [short, long]
eval_seeds: [0, 1, 2]
rl: {}                     # configs/rl.yaml as shipped
classifier: {}             # configs/classifier.yaml as shipped
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_seeds: [0]
accept_routes: val  # keep each new policy only if DeFIX is not worse here (stage2/acceptance.py)
accept_seeds: [0, 1]
baselines: [autopilot, cruise, sumo, overtaker, il, rl]
workers: 2
episode: {camera_every_n: 0}
