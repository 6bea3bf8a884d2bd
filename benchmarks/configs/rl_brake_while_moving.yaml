# configs/rl.yaml with braking paid while moving, not while waiting (train-rl --config layers
# these keys over configs/rl.yaml): the reward lever of docs/results.md, "What the policy sees".
reward: {brake_hazard_min_speed_mps: 0.5}
