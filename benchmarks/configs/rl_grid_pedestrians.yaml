# configs/rl.yaml with walkers in the trainable grid (train-rl --config layers these keys over
# configs/rl.yaml): the jaywalker lever of docs/results.md, "What the policy sees".
grid_channels: [vehicles, pedestrians]
