"""sim layer of defix_sumo."""
