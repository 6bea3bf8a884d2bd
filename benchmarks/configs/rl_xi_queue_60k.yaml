# rl_xi_queue.yaml with twice the frames (as rl_60k.yaml): does the stuck-car policy need a
# longer run once the reward pays the pass from behind a queue?
reward: {xi_covers_stuck_queue: true}
frames: 60000
eps_anneal_frames: 30000
eval_from_frames: 30000
buffer_size: 60000
