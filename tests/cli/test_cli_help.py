"""Every option of every verb has help text, and ``--help`` shows its default."""

from __future__ import annotations

import argparse

import pytest

from defix_sumo.cli import VERBS, common


class _Parsed(Exception):
    def __init__(self, parser: argparse.ArgumentParser) -> None:
        super().__init__(parser.prog)
        self.parser = parser


def _parser_of(verb: str, monkeypatch: pytest.MonkeyPatch) -> argparse.ArgumentParser:
    def stop(self: argparse.ArgumentParser, *args: object, **kwargs: object) -> None:
        raise _Parsed(self)

    monkeypatch.setattr(common.VerbParser, "parse_args", stop)
    with pytest.raises(_Parsed) as got:
        VERBS[verb]([])
    return got.value.parser


@pytest.mark.parametrize("verb", list(VERBS))
def test_every_option_has_help_and_shows_its_default(
    verb: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    parser = _parser_of(verb, monkeypatch)
    assert isinstance(parser, common.VerbParser)
    undocumented = [
        a.option_strings or [a.dest]
        for a in parser._actions
        if not a.help and not isinstance(a, argparse._HelpAction)
    ]
    assert undocumented == []
    assert parser.formatter_class is argparse.ArgumentDefaultsHelpFormatter
