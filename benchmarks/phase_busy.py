"""How busy the machine's cores are in each step of a running `loop`, from its log.

Usage: python benchmarks/phase_busy.py LOOP_LOG [--out TSV]   (start it beside the loop)
       python benchmarks/phase_busy.py --summary TSV

Every second it reads the whole machine's CPU counters (``/proc/stat``) and the loop's last
``[loop]`` line, and writes ``time  busy-share  line`` to ``TSV``; it stops when the loop says
``stopped:``. The line names what runs: a step the loop announced, or, after a timing line
``X: N s``, the work that follows X (``mine: 2 s`` inside "fix KIND" is train-rl).
``--summary`` prints each line's seconds and mean busy share. A step whose share is well under
1.0 leaves cores idle (a tail of long jobs, a process waiting on another): the only time a
better schedule could win without less work. Linux only.
"""

from __future__ import annotations

import argparse
import time
from collections import defaultdict
from pathlib import Path


def _cpu() -> tuple[int, int]:
    """(all jiffies, idle + iowait jiffies) since boot."""
    fields = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    return sum(fields), fields[3] + fields[4]


def _step(log: Path, current: str) -> str:
    """The loop's last ``[loop]`` line (module docs: what it says runs)."""
    try:
        lines = log.read_text(errors="ignore").splitlines()
    except FileNotFoundError:
        return current
    said = [ln for ln in lines if ln.startswith("[loop]")]
    return said[-1] if said else current


def sample(log: Path, out: Path) -> None:
    total, idle = _cpu()
    step = "start"
    with out.open("w") as f:
        while True:
            time.sleep(1.0)
            t, i = _cpu()
            busy = 1.0 - (i - idle) / max(1, t - total)
            total, idle = t, i
            step = _step(log, step)
            f.write(f"{time.time():.0f}\t{busy:.3f}\t{step}\n")
            f.flush()
            if "stopped:" in step:
                return


def summary(tsv: Path) -> None:
    seconds: dict[str, int] = defaultdict(int)
    busy: dict[str, float] = defaultdict(float)
    for line in tsv.read_text().splitlines():
        _, share, step = line.split("\t", 2)
        seconds[step] += 1
        busy[step] += float(share)
    for step in seconds:  # in order of first appearance
        print(f"{seconds[step]:6d} s  busy {busy[step] / seconds[step]:.2f}  {step}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("log", type=Path, nargs="?")
    ap.add_argument("--out", type=Path, default=Path("phase_busy.tsv"))
    ap.add_argument("--summary", type=Path, default=None)
    args = ap.parse_args()
    if args.summary is not None:
        summary(args.summary)
    elif args.log is not None:
        sample(args.log, args.out)
    else:
        ap.error("give LOOP_LOG, or --summary TSV")


if __name__ == "__main__":
    main()
