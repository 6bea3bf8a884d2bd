"""pipeline layer of defix_sumo."""
