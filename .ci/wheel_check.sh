#!/usr/bin/env bash
# The wheel runs on its own: built from this checkout, installed (not editable) into a fresh venv
# whose other packages come from this environment, run from a folder with no checkout in it,
# models/ fetched by the fetch-models verb. Both README-level evaluations must run.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python -m pip wheel -q --no-deps --no-build-isolation -w "$work/dist" "$repo"
python -m venv --system-site-packages "$work/venv"
py="$work/venv/bin/python"
"$py" -m pip install -q --no-deps "$work"/dist/defix_sumo-*.whl
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$py" - "$repo" <<'PY'
import sys
import defix_sumo
from defix_sumo.resources import project_root
assert sys.argv[1] not in defix_sumo.__file__, defix_sumo.__file__  # the wheel, not the checkout
assert (project_root() / "networks" / "town05.net.xml").is_file(), project_root()
print("wheel:", defix_sumo.__file__, "assets:", project_root())
PY
"$py" -m defix_sumo fetch-models --from "$repo" --out models
"$py" -m defix_sumo validate short
"$py" -m defix_sumo evaluate --agent autopilot --routes short --limit 1 --no-log --out ev_autopilot
"$py" -m defix_sumo evaluate --agent defix --library models/defix --routes short --limit 1 --no-log \
  --out ev_defix
echo "wheel check: passed"
