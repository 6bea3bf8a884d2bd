"""Entry point for ``python -m defix_sumo VERB``."""

from defix_sumo.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
