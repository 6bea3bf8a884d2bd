# configs/rl.yaml with red lights in the trainable grid and braking paid only while moving (train-rl
# --config layers these keys over configs/rl.yaml): the runner policy on `long` waits too long
# before lights with the grid alone (docs/results.md, "Red lights in the runner policy's grid").
grid_channels: [vehicles, light_red]
reward: {brake_hazard_min_speed_mps: 0.5}
