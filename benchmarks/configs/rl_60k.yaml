# configs/rl.yaml with twice the frames (and ε annealed, checkpoints evaluated, over twice as
# many): does a harder training set (queue minis, docs/results.md) need a longer run?
frames: 60000
eps_anneal_frames: 30000
eval_from_frames: 30000
buffer_size: 60000
