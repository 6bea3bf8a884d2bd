"""Stage 2 of DeFIX: the loop that finds the agent's failures and fixes them with RL.

Owns: :mod:`.mine` (infraction spots in MCAP logs → mini-scenario route XML with the
failure's surroundings), :mod:`.train_rl` (one TorchRL DQN policy per mini-scenario kind, with
:mod:`.exploration`, :mod:`.prioritized_replay` and :mod:`.background_eval`),
:mod:`.classifier_data` and :mod:`.train_classifier` (the policy classifier: IL or which RL
policy, from sensor inputs only), :mod:`.loop` (evaluate → mine → train → classify → evaluate,
iteration after iteration, resumable) and :mod:`.report` (Table II). The policy library itself
is :mod:`defix_sumo.agents.policy_library`, since the DeFIX agent reads it.

May import: ``envs``, ``runtime``, ``control``, ``agents``, ``data``, ``record``, ``sensors``,
``sim``, ``metrics`` and the foundation modules. Never ``stage1``, ``replay`` or ``cli``
(``tests/test_layers.py``).
"""
