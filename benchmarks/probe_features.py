"""Can the frozen IL features see whether the lane to the left is free? A linear probe.

The RL state is the IL brake net's frozen 704-d feature. The brake net learned from an expert
that ignores oncoming traffic (its vehicle rule keeps cars within 60° of the ego's heading), so
nothing trained it to represent a car in the opposite lane — the lane a pass on a one-lane
street must use. This probe measures it: on the stuck-vehicle mini-scenarios, driven with held
random actions, every 5th step is labelled from ground truth "a vehicle is in the left lane
corridor ahead" (1.75–5.25 m to the left, −5 to 30 m ahead, in the ego frame); a logistic
regression on (a) the frozen features and (b) the raster's ``vehicles`` channel average-pooled
to 32×32 is fitted on 70 % of the scenarios and scored on the other 30 %.

    python benchmarks/probe_features.py SCEN_DIR [--episodes-per-scenario 4]

Writes benchmarks/results/probe_features.json.

``--target walker_ahead --channel pedestrians`` asks the same of walkers, on jaywalker minis:
"a pedestrian in the ego's corridor ahead" (within 3.5 m to either side, 0 to 30 m ahead),
from the frozen features and from the pooled ``pedestrians`` channel (``--il`` names the IL
checkpoint whose features are probed). Writes ``probe_features_walker_ahead.json``.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import torch


def _left_lane_occupied(state) -> bool:  # noqa: ANN001
    ego = state.ego
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    for a in state.actors:
        if a.kind not in ("vehicle", "static"):
            continue
        dx, dy = a.x - ego.x, a.y - ego.y
        lon, lat = c * dx + s * dy, -s * dx + c * dy
        if -5.0 <= lon <= 30.0 and 1.75 <= lat <= 5.25:
            return True
    return False


def _walker_ahead(state) -> bool:  # noqa: ANN001
    ego = state.ego
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    for a in state.actors:
        if a.kind != "pedestrian":
            continue
        dx, dy = a.x - ego.x, a.y - ego.y
        lon, lat = c * dx + s * dy, -s * dx + c * dy
        if 0.0 <= lon <= 30.0 and abs(lat) <= 3.5:
            return True
    return False


TARGETS = {"left_lane": _left_lane_occupied, "walker_ahead": _walker_ahead}
"""Ground-truth labels a probe can be asked for."""


def collect(
    scen: Path,
    per_scenario: int,
    seed: int = 0,
    target: str = "left_lane",
    channel: str = "vehicles",
) -> dict[str, np.ndarray]:
    from defix_sumo.envs.driving import EnvConfig, MiniScenarioEnv
    from defix_sumo.sensors.raster_config import channel_index

    env = MiniScenarioEnv(scen, config=EnvConfig())
    rng = np.random.default_rng(seed)
    vch = channel_index(channel)
    label_of = TARGETS[target]
    rows: dict[str, list] = {"raster": [], "target": [], "speed": [], "label": [], "scenario": []}
    for i in range(len(env.scenarios)):
        for k in range(per_scenario):
            obs, _ = env.reset(seed=seed * 1000 + i * 17 + k, options={"scenario": i})
            action, hold = 2, 0
            for _ in range(50):
                if hold == 0:
                    action, hold = int(rng.integers(4)), int(rng.integers(1, 10))
                hold -= 1
                rows["raster"].append(obs["raster"])
                rows["target"].append(obs["target"])
                rows["speed"].append(obs["speed_history"])
                rows["label"].append(label_of(env._episode.privileged_inputs.state))
                rows["scenario"].append(i)
                obs, _, term, trunc, _ = env.step(action)
                if term or trunc:
                    break
    env.close()
    out = {k: np.asarray(v) for k, v in rows.items()}
    out["vehicles"] = out["raster"][:, vch].astype(np.float32) / 255.0
    return out


def fit_probe(x_tr: np.ndarray, y_tr: np.ndarray, x_te: np.ndarray, y_te: np.ndarray) -> dict:
    torch.manual_seed(0)
    mu, sd = x_tr.mean(0), x_tr.std(0) + 1e-6
    xt = torch.tensor((x_tr - mu) / sd, dtype=torch.float32)
    xe = torch.tensor((x_te - mu) / sd, dtype=torch.float32)
    yt = torch.tensor(y_tr, dtype=torch.float32)
    lin = torch.nn.Linear(xt.shape[1], 1)
    pos = max(1.0, float(yt.sum()))
    loss_fn = torch.nn.BCEWithLogitsLoss(pos_weight=torch.tensor((len(yt) - pos) / pos))
    opt = torch.optim.Adam(lin.parameters(), lr=1e-2, weight_decay=1e-3)
    for _ in range(400):
        loss = loss_fn(lin(xt).squeeze(-1), yt)
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        pred = (lin(xe).squeeze(-1) > 0).numpy()
    tpr = float((pred & (y_te == 1)).sum() / max(1, (y_te == 1).sum()))
    tnr = float((~pred & (y_te == 0)).sum() / max(1, (y_te == 0).sum()))
    return {"balanced_accuracy": 0.5 * (tpr + tnr), "recall_occupied": tpr, "recall_free": tnr}


def main() -> None:
    from defix_sumo.agents.dqn import FrozenFeatures, policy_from_il
    from defix_sumo.resources import project_root

    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("scenarios", type=Path)
    p.add_argument("--episodes-per-scenario", type=int, default=4)
    p.add_argument("--grid", type=int, default=32, help="the channel pooled to GRID x GRID")
    p.add_argument("--target", choices=sorted(TARGETS), default="left_lane")
    p.add_argument("--channel", default="vehicles", help="the raster channel to pool")
    p.add_argument("--il", type=Path, default=Path("models") / "il_d2" / "best.pt")
    args = p.parse_args()
    torch.set_num_threads(1)
    data = collect(
        args.scenarios, args.episodes_per_scenario, target=args.target, channel=args.channel
    )
    il = args.il if args.il.is_absolute() else project_root() / args.il
    net = policy_from_il(il, [16], False)
    feats = FrozenFeatures(net.features.net)
    with torch.no_grad():
        f = torch.cat(
            [
                feats(
                    torch.from_numpy(data["raster"][i : i + 256]),
                    torch.from_numpy(data["target"][i : i + 256]),
                    torch.from_numpy(data["speed"][i : i + 256]),
                )
                for i in range(0, len(data["label"]), 256)
            ]
        ).numpy()
    pooled = torch.nn.functional.adaptive_avg_pool2d(
        torch.from_numpy(data["vehicles"])[:, None], args.grid
    )
    raw = pooled.flatten(1).numpy()
    scen = data["scenario"]
    ids = np.unique(scen)
    rng = np.random.default_rng(0)
    test_ids = set(rng.choice(ids, size=max(1, int(0.3 * len(ids))), replace=False).tolist())
    te = np.array([s in test_ids for s in scen])
    y = data["label"].astype(np.int64)
    report = {
        "samples": int(len(y)),
        "occupied_share": float(y.mean()),
        "test_scenarios": sorted(int(s) for s in test_ids),
        "frozen_il_features_704": fit_probe(f[~te], y[~te], f[te], y[te]),
        f"raster_{args.channel}_{args.grid}x{args.grid}": fit_probe(
            raw[~te], y[~te], raw[te], y[te]
        ),
        "target": args.target,
        "il_checkpoint": str(args.il),
    }
    name = (
        "probe_features.json"
        if args.target == "left_lane"
        else f"probe_features_{args.target}.json"
    )
    out = Path(__file__).parent / "results" / name
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(report, indent=1))
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
