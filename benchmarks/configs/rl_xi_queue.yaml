# configs/rl.yaml with the reward's xi also behind cars standing in a queue headed by a stuck car
# or box (sim/reward.py, RewardWeights.xi_covers_stuck_queue): pulling out from behind such a
# queue is paid as from behind the stuck car, not charged -V (docs/results.md).
reward: {xi_covers_stuck_queue: true}
