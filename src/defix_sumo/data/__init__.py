"""data layer of defix_sumo."""
