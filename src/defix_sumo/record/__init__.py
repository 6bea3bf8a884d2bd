"""record layer of defix_sumo."""
