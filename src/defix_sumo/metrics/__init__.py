"""metrics layer of defix_sumo."""
