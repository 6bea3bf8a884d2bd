# Stage 1 at the paper's scale (python -m defix_sumo stage1 --config ...); see pipeline/stage1.py
d0_samples: 20000        # the paper: ~22k
collect_seeds: [0]
dagger_rounds: 2
dagger_samples: 4000     # per round (the paper: ~2k)
epochs: null             # null = configs/il.yaml's
eval_seeds: [0, 1, 2]
eval_sets: [short, long]
eval_limit: null         # all routes
workers: 2
