# The paper's scale: full route sets, 3 evaluation seeds, up to 3 iterations (one failure kind
# fixed per iteration), every baseline row of Table II. About 1.6 h on 2 cores: iterations 0-2
# 66 min, baselines 29 min (docs/defix.md, "Status"; it stopped after 2 iterations, no labelled
# failure kind left).
iterations: 3
il_checkpoint: models/il_d2/best.pt
train_routes: train-fit  # train less its validation routes
train_seeds: [0]
eval_sets: [short, long]
eval_seeds: [0, 1, 2]
rl: {}                     # configs/rl.yaml as shipped
classifier: {}             # configs/classifier.yaml as shipped
classifier_routes: train-fit
classifier_held_out: val  # picks the classifier checkpoint: never an evaluation set
classifier_seeds: [0]
baselines: [autopilot, cruise, sumo, overtaker, il, rl]
workers: 2
episode: {camera_every_n: 0}
