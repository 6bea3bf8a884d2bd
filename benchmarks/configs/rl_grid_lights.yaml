# DQN on the frozen IL features (stage2/train_rl.py); one frame = one decision held for
# decision_period simulation steps.
frames: 30000               # decisions collected
decision_period: 5          # [steps] an action is held (4 Hz at 20 Hz)
frames_per_batch: 64
init_random_frames: 1000     # frames before the first gradient step
buffer_size: 40000          # [frames]; every frame of a 30k run; 13.9 kB a frame with the 32x32 grid and next state: 0.56 GB (benchmarks/bench_rl_buffer.py)
batch_size: 64
updates_per_batch: 16
lr: 0.0005
reward_scale: 0.01         # the learner sees R x 0.01 (Q-targets ~1-50, not 10^3)
gamma: 0.99
n_steps: 5                  # n-step return (paper: 5)
double_dqn: true
dueling: false
vehicle_grid: 32            # the vehicles channel pooled to 32x32 beside the frozen features (docs/results.md); 0 = frozen features alone
grid_encoder: 64            # a trainable CNN of this width reads the grid (needs vehicle_grid % 4 == 0; 0 = the cells go in flat; docs/results.md: 80.4 vs 76.7 % held out for 16x16 flat)
reward: {}                  # overrides of the reward's weights in training (sim/reward.py RewardWeights), e.g. {brake_hazard_min_speed_mps: 0.5}
grid_channels: [vehicles, light_red]   # the lever of docs/results.md, "What the policy sees": red lights in the trainable grid
hidden: [128, 64]
target_update_every: 500    # gradient steps between hard target copies
eps_init: 1.0
eps_end: 0.05
eps_anneal_frames: 15000
explore_hold_max: 20        # [decisions] an exploratory action is held 1..20 decisions (ez-greedy)
eval_every_frames: 5000
eval_episodes: 60           # greedy episodes per checkpoint evaluation: with 20 the best checkpoint was picked by noise (3 seeds held out: 76.4 vs 85.1 %, docs/results.md)
eval_from_frames: 15000      # no evaluation while ε anneals: the 5k/10k checkpoints scored 0.00-0.17 where the best scored 0.48-0.60 (2 runs, docs/benchmarks.md)
eval_in_background: true    # checkpoint evaluations in a second process while collection goes on (stage2/background_eval.py)
eval_workers: 2             # processes an evaluation's seeds are split over (same figures as one)
eval_seed: 10000            # evaluation seeds 10000.. are never used in training
seed: 0
pipelined: true             # the workers collect the next batch while the trainer updates on this one (policy one batch behind; docs/benchmarks.md)
checkpoint_every_s: 10.0    # [s] longest time between two writes of last.pt (and at every evaluation)
workers: 2                  # collector processes: a sync collector leaves the trainer's core idle while one collects (5k frames: 120 vs 210 s on 2 cores, docs/benchmarks.md)
traffic_vehicles: null      # null = the episode default
traffic_pedestrians: null
torch_threads: 1
warm_pool: 0                # > 0: traffic seeds from a pool of N, each (mini, seed)'s warm-up saved and restored (runtime/warm_start.py); 8: the same held-out success over 3 seeds, 5-11 % less CPU a run (docs/results.md, "Warm resets")
approach_share: 0.0          # share of training resets started on the approach at 7 m/s, 15-25 m before the spot (0 = the minis own starts at rest)
prioritized_replay: false   # sample by TD error (stage2/prioritized_replay.py); 3 seeds: 82.7 / 76.9 % held out, the same as uniform (docs/results.md)
priority_alpha: 0.6
priority_beta: 0.4
