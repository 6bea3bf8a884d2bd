"""Small file helpers: writes that matter are atomic (temp file, fsync, rename)."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


FILE_MODE = 0o666 & ~_umask()
"""The mode ``open`` gives a new file in this process (0644 under the usual umask 022), read
once at import: ``os.umask`` can only be read by setting it, which no thread should race."""


def publish(fd: int) -> None:
    """Give a file written through a temporary one the mode a plain ``open`` would have.

    ``tempfile.mkstemp`` makes its files 0600: moved into place as they are, results in a
    shared folder would be unreadable to a colleague.
    """
    os.fchmod(fd, FILE_MODE)


def atomic_write_bytes(
    path: Path, data: bytes, check: Callable[[Path], object] | None = None
) -> None:
    """Write ``data`` to ``path`` so readers see the old file or the new one, never half.

    The file gets the mode a plain ``open`` would give it (0644 under the usual umask), not
    the 0600 of the temporary file it is written through: result folders are shared. With
    ``check``, the complete temporary file is handed to it first, and an exception it raises
    leaves ``path`` as it was.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
            publish(fh.fileno())
        if check is not None:
            check(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_json(path: Path, obj: Any) -> None:
    """Atomically write ``obj`` as indented JSON."""
    atomic_write_bytes(path, (json.dumps(obj, indent=2, sort_keys=False) + "\n").encode())


def read_json(path: Path) -> Any | None:
    """Parse a JSON file, or ``None`` if it is missing or unreadable (an interrupted write)."""
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


def relative_within(path: str | Path, root: Path | None) -> str:
    """``path`` relative to ``root`` when it lies inside it, else as given (POSIX separators).

    ``root`` ``None`` is the working directory. Why: files that travel — mined minis, shipped
    models, their cards — name the paths they came from without the directory layout of the
    machine that wrote them.
    """
    given = Path(path)
    base = Path.cwd() if root is None else Path(root)
    # lexically first: a path through a link inside root (routes/ -> src/defix_sumo/assets/)
    # keeps the name it was given; then with links resolved
    for a, b in (
        (os.path.abspath(given), os.path.abspath(base)),
        (given.resolve(), base.resolve()),
    ):
        try:
            return Path(a).relative_to(b).as_posix()
        except ValueError:
            continue
    return given.as_posix()
