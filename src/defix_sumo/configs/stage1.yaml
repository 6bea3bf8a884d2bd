# Stage 1 at the paper's scale (python -m defix_sumo stage1 --config ...); see stage1/run.py
d0_samples: 20000        # the paper: ~22k
train_routes: train-fit  # train less its validation routes (resources.VALIDATION_EVERY_N)
validation_routes: val   # every round is scored here in closed loop; the best by DS is shipped
validation_seeds: [0, 1, 2]
collect_seeds: [0]
moving_brake_every_n: 0  # extra samples while the expert brakes at speed (0 = off)
dagger_rounds: 2
dagger_samples: 4000     # per round (the paper: ~2k)
dagger_seeds: [0, 1, 2]  # each round drives every train route with each seed
dagger_mode: takeover    # the paper's: the expert acts where the two disagree (label: Ross et al.,
                         # the IL agent keeps the wheel; what stage1_fullsets.yaml runs)
train_seeds: [0]         # one DAgger chain per training seed; rounds scored as their mean
round_checkpoint: best   # best: best open-loop F1 epoch (also drives the last: validate_last_epoch);
                         # last: the final epoch
validation_reference: true  # the autopilot on the validation routes too (the curve's yardstick)
epochs: null             # null = configs/il.yaml's
eval_rounds: all         # all | selected: which rounds short/long score
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: null         # all routes
workers: 2
