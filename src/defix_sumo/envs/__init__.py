"""envs layer of defix_sumo."""
