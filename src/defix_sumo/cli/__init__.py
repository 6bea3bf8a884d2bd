"""Command line: ``python -m defix_sumo VERB`` (or ``defix-sumo VERB``).

Verbs are small functions registered in :data:`VERBS`; each parses its own arguments and calls a
pipeline function, so everything the CLI does is also callable from Python.

Layout: one module per group of verbs (:mod:`~defix_sumo.cli.evaluate`,
:mod:`~defix_sumo.cli.town`, :mod:`~defix_sumo.cli.replay`, :mod:`~defix_sumo.cli.learning`),
each importing only :mod:`~defix_sumo.cli.common` for the options they share, never another verb
module. A new verb is therefore one new module plus one line in :data:`VERBS`, and no verb
module can pull in another's dependencies or form an import cycle.

Owns: one module per group of verbs, :mod:`.common` for the options they share.

May import: ``stage1``, ``stage2``, ``replay``, ``envs``, ``runtime``, ``authoring``, ``control``,
``agents``, ``data``, ``record``, ``sensors``, ``sim``, ``metrics`` and the foundation modules:
it is the top (``tests/test_layers.py``).
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable

from defix_sumo.cli import (
    classifier,
    evaluate,
    learning,
    loop,
    mine,
    models,
    replay,
    rl,
    town,
    validate,
)

logger = logging.getLogger("defix_sumo")

VERBS: dict[str, Callable[[list[str]], int]] = {
    "evaluate": evaluate.cmd_evaluate,
    "build-town": town.cmd_build_town,
    "make-routes": town.cmd_make_routes,
    "validate": validate.cmd_validate,
    "town-map": town.cmd_town_map,
    "replay": replay.cmd_replay,
    "stage1": learning.cmd_stage1,
    "collect": learning.cmd_collect,
    "train-il": learning.cmd_train_il,
    "dagger": learning.cmd_dagger,
    "ship-il": learning.cmd_ship_il,
    "mine": mine.cmd_mine,
    "train-rl": rl.cmd_train_rl,
    "train-classifier": classifier.cmd_train_classifier,
    "loop": loop.cmd_loop,
    "report": loop.cmd_report,
    "ship": loop.cmd_ship,
    "fetch-models": models.cmd_fetch_models,
}
"""Verb → handler, in the order ``--help`` lists them; later stages register theirs here."""


def main(argv: list[str] | None = None) -> int:
    """Entry point: dispatch ``argv[0]`` to its verb and turn user errors into exit code 2.

    Errors the user can fix (bad scenario, network, checkpoint or config files:
    ``USER_ERRORS``) print one ``error:`` line instead of a traceback; Ctrl-C exits 130 and says
    the finished routes are kept, because the verbs resume where they stopped.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("-V", "--version"):
        from defix_sumo import __version__

        print(f"defix_sumo {__version__}")
        return 0
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: python -m defix_sumo [--version] VERB [options]\n\nverbs:")
        for name, fn in VERBS.items():
            print(f"  {name:<12} {(fn.__doc__ or '').strip().splitlines()[0]}")
        return 0
    verb, rest = argv[0], argv[1:]
    if verb not in VERBS:
        print(f"unknown verb {verb!r}; expected one of {', '.join(VERBS)}", file=sys.stderr)
        return 2
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    from defix_sumo.errors import USER_ERRORS

    try:
        return VERBS[verb](rest)
    except USER_ERRORS as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            "interrupted: finished routes are kept; rerun the same command to continue",
            file=sys.stderr,
        )
        return 130
