parts:
- d0
- d1s1
val_fraction: 0.15
widths:
- 16
- 32
- 64
- 128
- 128
pool_grid: 2
speed_chunk: 10
speed_window: null
speed_dropout: 0.5
optimizer: adam
lr: 0.001
momentum: 0.9
weight_decay: 0.0
batch_size: 32
epochs: 12
lr_milestones:
- 10
- 20
lr_gamma: 0.1
pos_weight: 2.0
pos_weight_cap: 10.0
grad_clip: 10.0
moving_brake_weight: 4.0
seed: 1
split_seed: null
num_workers: 0
torch_threads: 2
device: cpu
threshold: 0.5
resume: true
max_batches_per_epoch: null
in_memory: true
