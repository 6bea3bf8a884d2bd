"""defix_sumo: detect where a learned driving agent fails on SUMO and fix it with RL (DeFIX)."""

__version__ = "0.2.0"
