# The DeFIX policy classifier (stage2/train_classifier.py): IL + one class per library policy,
# trained from scratch on the IL agent's labelled drives.
trunk: own                # own: a CNN of its own (the paper); il_features: a head on the IL net's frozen features, one image network a DeFIX step but a lower held-out recall (docs/benchmarks.md)
label_rule: hazard        # hazard: while the ego faces a scenario actor of the policy's kind, moving too (docs/defix.md); window: from the first stop facing it; paper: reward <= 0
epochs: 3
batch_size: 64
lr: 0.001
weight_decay: 0.0001
widths: [16, 32, 64, 128, 128]   # trunk own only
speed_chunk: 10           # trunk own only: speeds per LSTM step, as the IL configs
class_weighting: true     # loss weight n / (K n_k) per class
sampling: shuffle         # shuffle: every state once an epoch; balanced: each class drawn equally often (with replacement)
seed: 0
torch_threads: 2
il_recall_target: null    # the operating point: a policy wins a vote only by the logit margin over IL that keeps this share of the held-out IL states with IL (e.g. 0.98; stored in the checkpoint); null: the plain argmax (docs/defix.md)
policy_precision_target: null  # with il_recall_target: a margin per class instead, for this held-out precision of every policy class too (e.g. 0.5); null: one margin for all
