"""sensors layer of defix_sumo."""
