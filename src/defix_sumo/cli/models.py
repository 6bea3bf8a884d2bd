"""CLI verb ``fetch-models``: copy the shipped ``models/`` from a checkout of the repository.

Why a verb: the wheel carries the code, configs, networks and route sets but not the trained
models (22 MB, and a user may want another release's). A checkout (a folder, or anything
``git clone`` takes: a path or a URL, with ``@TAG`` or ``@BRANCH``) supplies them.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from defix_sumo.cli.common import VerbParser


def cmd_fetch_models(argv: list[str]) -> int:
    """Copy models/ (the IL agent, the DeFIX agent, ...) from a checkout or a git repository."""
    p = VerbParser(prog="defix_sumo fetch-models", description=cmd_fetch_models.__doc__)
    p.add_argument(
        "--from",
        dest="source",
        required=True,
        help="a checkout's folder, or a git repository (path or URL, optionally @TAG or @BRANCH)",
    )
    p.add_argument("--out", type=Path, default=Path("models"), help="where models/ goes")
    p.add_argument("--force", action="store_true", help="replace an existing --out folder")
    args = p.parse_args(argv)
    from defix_sumo.resources import ResourceError

    if args.out.exists() and not args.force:
        raise ResourceError(f"--out {args.out}: exists already (--force replaces it)")
    with tempfile.TemporaryDirectory(prefix="defix_models_") as tmp:
        models = _models_of(args.source, Path(tmp))
        staged = args.out.with_name(f".{args.out.name}.partial")
        shutil.rmtree(staged, ignore_errors=True)
        shutil.copytree(models, staged)
        if args.out.exists():
            shutil.rmtree(args.out)
        staged.rename(args.out)  # a killed copy leaves no half models/ folder
    names = sorted(d.name for d in args.out.iterdir() if d.is_dir())
    print(f"wrote {args.out}: {', '.join(names)}")
    return 0


def _models_of(source: str, scratch: Path) -> Path:
    """The ``models/`` folder of ``source``: a checkout as it is, or a fresh shallow clone."""
    from defix_sumo.resources import ResourceError

    folder = Path(source)
    if (folder / "models").is_dir():
        return folder / "models"
    url, at, rev = source.rpartition("@")
    if not at or "/" in rev or ":" in rev:  # an "@" of user@host, not of a revision
        url, rev = source, ""
    clone = scratch / "repo"
    command = ["git", "clone", "--quiet", "--depth", "1", *(["--branch", rev] if rev else [])]
    done = subprocess.run([*command, url, str(clone)], capture_output=True, text=True)
    if done.returncode != 0 or not (clone / "models").is_dir():
        why = done.stderr.strip().splitlines()[-1:] or ["no models/ folder in it"]
        raise ResourceError(f"--from {source}: not a checkout with models/ ({why[0]})")
    print(f"cloned {url}{'@' + rev if rev else ''}", file=sys.stderr)
    return clone / "models"
