"""The errors a user can cause with bad input; the CLI prints them without a traceback.

One base class, :class:`UserError`, at the bottom of the package: each reader that can be handed
a bad file or option (config, resources, network, scenario, log, dataset, checkpoint) raises a
subclass of it, so the CLI turns every one of them into one ``error:`` line and exit status 2
without knowing the readers, and without importing torch or libsumo to catch them.
"""

from __future__ import annotations


class UserError(Exception):
    """Bad input the user can fix; the message names the file or option and what was expected."""


class CheckpointError(UserError, RuntimeError):
    """A checkpoint file is missing, unreadable, of the wrong kind or does not fit.

    Defined here, not in ``agents/checkpoint.py``, so the CLI can catch it without importing
    torch (which costs seconds on every verb).
    """


class AgentError(UserError, ValueError):
    """An agent asked for by name that does not exist, or lacks the files it needs."""


class LibraryError(UserError, ValueError):
    """A policy library that holds no policy, or not the ones asked for."""


class RunDirError(UserError, FileNotFoundError):
    """A run or result directory is missing, or lacks what a verb reads from it."""


USER_ERRORS: tuple[type[Exception], ...] = (UserError,)
"""What the CLI catches: every subclass of :class:`UserError`."""
