"""agents layer of defix_sumo."""
