"""control layer of defix_sumo."""
