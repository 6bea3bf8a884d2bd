# IL brake-net training (stage1.train_il.TrainILConfig; flat keys, grouped by concern).
# Paper: SGD lr 1e-2, momentum 0.9, batch 32, 50 epochs, lr x0.1 at epochs 10 and 20.
# Defaults differ for a CPU budget: fewer epochs, and Adam lr 1e-3, because SGD at the paper's
# settings left the BCE flat for 4 epochs on a synthetic brake task where Adam reached val F1 0.9
# (for the paper's recipe set optimizer: sgd, lr: 0.01).

# --- data
parts: null              # part names/indices to train on (null = all: D0, D1, ...)
val_fraction: 0.15       # share of *routes* held out for validation [0, 1)

# --- model
widths: [16, 32, 64, 128, 128]  # conv channels: 4x4/4 stem, then 3x3/2 layers
pool_grid: 2             # final feature map pooled to pool_grid x pool_grid
speed_chunk: 10          # speeds per LSTM step: 12 steps of 10 speeds (1 = 120 steps of 1 speed,
                         # 3x the LSTM's CPU time; benchmarks/bench_world.py agent mode)
speed_window: null       # newest speeds the net may use: null = all 120 (paper), 1 = current only
speed_dropout: 0.5       # probability of zeroing a sample's speed features in training (CILRS);
                         # with moving_brake_weight 4: val DS 51.0 vs 47.4 without (docs/results.md)

# --- optim
optimizer: adam          # adam | sgd (paper)
lr: 0.001                # paper (sgd): 0.01
momentum: 0.9            # sgd only
weight_decay: 0.0
batch_size: 32
epochs: 8                # reduced run (configs/il.yaml: 12, paper: 50)
lr_milestones: [6]       # [epoch] lr *= lr_gamma
lr_gamma: 0.1
pos_weight: 2.0          # BCE weight of brake=1: null (none), auto (neg/pos, capped), or a number.
                         # auto (~4.6 on D0) put the 0.5 threshold at P 0.83 / R 0.95 (F1 0.886);
                         # 2.0 is where the D0 threshold sweep peaked (F1 0.91; docs/results.md)
pos_weight_cap: 10.0
grad_clip: 10.0          # max grad norm (null = off)
moving_brake_weight: 4.0 # loss weight of "brake" samples taken at more than 1 m/s (the onsets)

# --- run
seed: 0
split_seed: null         # seed of the validation route split only (null = seed)
num_workers: 0
torch_threads: 2         # torch.set_num_threads during training (0 = leave as is)
device: cpu
threshold: 0.5           # brake iff sigmoid(logit) >= threshold (metrics)
resume: true             # continue from out_dir/last.pt if present
max_batches_per_epoch: null  # cap for smoke runs
in_memory: true          # load samples into RAM before training (random memmap reads are slow)
