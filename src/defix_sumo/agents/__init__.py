"""The drivers: every agent, learned or not, and the files their nets live in.

Owns: :mod:`.base` (the ``Agent`` protocol, ``Decision``, ``Control`` and the two input types:
``SensorObservation`` and ``PrivilegedInputs``), :mod:`.autopilot` (the privileged rules),
:mod:`.baselines`, :mod:`.il_net` / :mod:`.il_agent` / :mod:`.il_runtime` (the brake classifier
and where it runs), :mod:`.dqn` (the Q-head on the frozen IL features), :mod:`.overtaker`,
:mod:`.policy_classifier`, :mod:`.policy_library`, :mod:`.switching` and :mod:`.defix_agent`
(the DeFIX agent), :mod:`.checkpoint` and :mod:`.registry` (agents by name).

May import: ``sim`` (the state agents read), ``sensors`` (the raster they see), ``metrics``
and the foundation modules. Never ``control``: agents decide, the shared controllers execute,
so no agent can steer on its own (``tests/test_layers.py``).
"""
