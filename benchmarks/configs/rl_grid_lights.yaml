# configs/rl.yaml with red lights in the trainable grid (train-rl --config layers these keys
# over configs/rl.yaml): the runner lever of docs/results.md, "Red lights in the runner
# policy's grid".
grid_channels: [vehicles, light_red]
