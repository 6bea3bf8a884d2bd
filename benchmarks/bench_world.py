"""World steps per second on the bundled town, layer by layer.

Modes (each a fresh simulation, same seed, after a warm-up):
  bare      libsumo.simulationStep only (with our SUMO options and background traffic)
  state     + ego placement and the privileged state (context subscriptions)
  control   + planner, autopilot hazard rules, PID control, kinematic model, infraction monitor
  agent     + bird's-eye raster and an IL network forward (random weights; the cost is the same),
            on each runtime named by --il-runtime (default: what ILAgent picks, ONNX Runtime)
  episode   the package's own stepping loop, ``Episode.step`` driven by the autopilot (what
            evaluate runs: monitor, reward terms, contact physics), no log
  episode_nocontact   the same with ``contact_physics: false`` (the cost of contact physics)
  episode_il          ``Episode.step`` driven by the IL agent (raster every step)
  episode_defix_il    driven by the DeFIX agent (IL + policy classifier + one RL policy; random
                      weights) with the classifier voting IL: IL acts, the classifier runs
  episode_defix_rl    the same with the classifier voting the RL policy: the RL head acts
                      (--defix own/1,own/5,head/5: classifier form and vote period to time)
  episode_rl          driven by the RL policy alone (decides every 5th step)
Episode modes draw the raster only for steps whose decision reads it, as evaluate does
(``wants_raster``); --raster-every-step draws it every step.

Usage: python benchmarks/bench_world.py [--vehicles 100] [--pedestrians 30] [--steps 3000]
Writes benchmarks/results/world.json. Run on a quiet machine; pin to one core with taskset.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import libsumo
import numpy as np

from defix_sumo.agents.autopilot import Autopilot, hazard_flags
from defix_sumo.agents.base import PrivilegedInputs, SensorObservation
from defix_sumo.control.low_level import LowLevelController
from defix_sumo.control.planner import RoutePlanner, point_to_ego_frame
from defix_sumo.control.vehicle_model import KinematicBicycle
from defix_sumo.resources import project_root
from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.infractions import InfractionMonitor
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.traffic import BackgroundTraffic, TrafficConfig
from defix_sumo.sim.world import World

ROOT = project_root()


def run(
    mode: str,
    vehicles: int,
    pedestrians: int,
    steps: int,
    warmup: int = 200,
    speed_chunk: int = 10,
    il_runtime: str = "auto",
) -> dict:
    net = NetworkMap(ROOT / "networks" / "town05.net.xml")
    scenario = load_scenario(ROOT / "routes" / "long" / "long_00.rou.xml", net)
    world = World(net, scenario, seed=0)
    world.start()
    traffic = BackgroundTraffic(net, TrafficConfig(vehicles=vehicles, pedestrians=pedestrians), 0)
    director = ScenarioDirector(world)
    director.update(0.0, 0.0)
    traffic.populate()
    planner = RoutePlanner(world.route.xy)
    controller = LowLevelController()
    model = KinematicBicycle()
    agent = Autopilot()
    monitor = InfractionMonitor(world.route.length_m, [], 0.05)
    x, y, yaw, v = world.ego_pose
    planner.localize(x, y)
    speeds = np.zeros(120, dtype=np.float32)
    rasterizer = il_agent = None
    if mode == "agent":
        from defix_sumo.sensors.bev import BevRasterizer

        rasterizer = BevRasterizer(net.path)
        # the evaluated agent's own path (checkpoint load, BN folding, tensor prep); random
        # weights cost the same as trained ones
        il_agent = _random_il_agent(il_runtime, speed_chunk)
    n_actors = []
    t0 = cpu0 = 0.0
    for i in range(warmup + steps):
        if i == warmup:
            t0 = time.perf_counter()
            cpu0 = time.process_time()
        if mode == "bare":
            libsumo.simulationStep()
            traffic.top_up()
            continue
        progress = planner.update(x, y)
        director.update(progress, v)
        state = world.state(progress, abs(planner.lateral_error_m), with_signals=mode == "agent")
        n_actors.append(len(state.actors))
        if mode in ("control", "agent"):
            monitor.update(state, world.signal_state)
            hazard = hazard_flags(state)
            raster = None
            if rasterizer is not None:
                raster = rasterizer.render(state, planner.waypoints)
            near = planner.near_waypoint()
            target = np.array(
                point_to_ego_frame(float(near[0]), float(near[1]), x, y, yaw), dtype=np.float32
            )
            sensors = SensorObservation(raster, target, speeds)
            decision = agent.decide(PrivilegedInputs(state, sensors, hazard))
            if il_agent is not None:
                il_agent.decide(sensors)  # the IL forward; the autopilot's decision drives
            control = controller.control(decision, state.ego, planner)
            x, y, yaw, v = model.step(
                x, y, yaw, v, control.steer, control.throttle, control.brake, 0.05
            )
        world.place_ego(x, y, yaw, v)
        world.step()
        traffic.top_up()
    elapsed = time.perf_counter() - t0
    cpu = time.process_time() - cpu0
    counts = (libsumo.vehicle.getIDCount(), libsumo.person.getIDCount())
    world.close()
    return {
        "mode": mode,
        "il_runtime": il_agent.runtime if il_agent is not None else None,
        "vehicles": vehicles,
        "pedestrians": pedestrians,
        "steps": steps,
        "steps_per_s": steps / elapsed,
        "ms_per_step": 1000 * elapsed / steps,
        # CPU time of this process: close to the wall time on a quiet machine, and the fairer
        # figure on a loaded one (other processes' time is not counted; cache effects are)
        "cpu_steps_per_s": steps / cpu,
        "cpu_ms_per_step": 1000 * cpu / steps,
        "alive_at_end": {"vehicles": counts[0], "persons": counts[1]},
        "mean_actors_in_context": float(np.mean(n_actors)) if n_actors else None,
    }


def _random_il_agent(il_runtime: str, speed_chunk: int = 10):  # noqa: ANN202
    """An ILAgent on random weights: the evaluated agent's own path at a trained net's cost."""
    import tempfile

    import torch

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_agent import ILAgent
    from defix_sumo.agents.il_net import KIND, BrakeNet
    from defix_sumo.sensors.raster_config import CHANNELS

    torch.set_num_threads(1)
    torch.manual_seed(0)
    brake_net = BrakeNet(in_channels=len(CHANNELS), image_size=128, speed_chunk=speed_chunk)
    ckpt = Path(tempfile.mkdtemp(prefix="bench_world_")) / "random.pt"
    save_checkpoint(ckpt, brake_net, KIND, brake_net.init_kwargs, raster_channels=list(CHANNELS))
    return ILAgent(ckpt, runtime=il_runtime)


def _random_defix_agent(vote: int, classifier: str = "own", vote_every: int = 1):  # noqa: ANN202
    """A DefixAgent on random weights whose classifier always votes ``vote``.

    ``classifier``: ``own`` (a CNN of its own: a second forward a step) or ``head`` (a head on
    the IL net's features: one forward a step); ``vote_every``: the classifier's vote period.
    The RL policy has the shipped state (``configs/rl.yaml``: 32×32 vehicle grid, encoder 64).
    """
    import tempfile

    import torch

    from defix_sumo.agents.checkpoint import load_checkpoint, save_checkpoint, weights_fingerprint
    from defix_sumo.agents.defix_agent import DefixAgent
    from defix_sumo.agents.dqn import KIND as DQN_KIND
    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.agents.policy_classifier import (
        HEAD_KIND,
        FeatureClassifierNet,
        PolicyClassifierNet,
    )
    from defix_sumo.agents.policy_classifier import KIND as CLF_KIND
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
    from defix_sumo.agents.switching import SwitchConfig
    from defix_sumo.sensors.raster_config import CHANNELS

    il = _random_il_agent("auto")
    tmp = Path(tempfile.mkdtemp(prefix="bench_defix_"))
    policy = policy_from_il(il.checkpoint.path, [128, 64], False, vehicle_grid=32, grid_encoder=64)
    save_checkpoint(tmp / "lib" / "p" / "best.pt", policy, DQN_KIND, policy.init_kwargs)
    PolicyLibrary(tmp / "lib").add(
        PolicyEntry("p", "agent_blocked", "stuck_vehicle", [], 1.0, "p/best.pt")
    )
    bias = torch.tensor([5.0, 0.0] if vote == 0 else [0.0, 5.0])
    if classifier == "head":
        fingerprint = weights_fingerprint(load_checkpoint(il.checkpoint.path).state_dict)
        head = FeatureClassifierNet(["il", "p"], fingerprint)
        with torch.no_grad():
            head.head[-1].weight.zero_()
            head.head[-1].bias.copy_(bias)
        path = save_checkpoint(tmp / "clf.pt", head, HEAD_KIND, head.init_kwargs)
    else:
        clf = PolicyClassifierNet(
            ["il", "p"], in_channels=len(CHANNELS), image_size=128, speed_chunk=10
        )
        with torch.no_grad():
            clf.head[-1].weight.zero_()
            clf.head[-1].bias.copy_(bias)
        path = save_checkpoint(
            tmp / "clf.pt", clf, CLF_KIND, clf.init_kwargs, raster_channels=list(CHANNELS)
        )
    switch = SwitchConfig(vote_every=vote_every)
    return DefixAgent(il.checkpoint.path, path, tmp / "lib", switch)


def run_episode(
    mode: str,
    vehicles: int,
    pedestrians: int,
    steps: int,
    warmup: int = 200,
    il_runtime: str = "auto",
    defix: str = "own/1",
    raster_on_demand: bool = True,
) -> dict:
    """Steps/s of ``Episode.step`` as evaluate drives it (no MCAP log, no camera).

    ``defix``: the DeFIX agent's ``CLASSIFIER/VOTE_EVERY`` (:func:`_random_defix_agent`).
    """
    from defix_sumo.runtime.episode import Episode, EpisodeConfig

    net = NetworkMap(ROOT / "networks" / "town05.net.xml")
    scenario = load_scenario(ROOT / "routes" / "long" / "long_00.rou.xml", net)
    cfg = EpisodeConfig(
        traffic=TrafficConfig(vehicles=vehicles, pedestrians=pedestrians),
        camera_every_n=0,
        contact_physics=mode != "episode_nocontact",
    )
    if mode == "episode_il":
        agent = _random_il_agent(il_runtime)
    elif mode.startswith("episode_defix"):
        classifier, vote_every = defix.split("/")
        agent = _random_defix_agent(
            0 if mode == "episode_defix_il" else 1, classifier, int(vote_every)
        )
    elif mode == "episode_rl":
        defix_agent = _random_defix_agent(1)
        agent = defix_agent.policies[0]
    else:
        agent = Autopilot()
    learned = mode in ("episode_il", "episode_rl") or mode.startswith("episode_defix")
    episode = Episode(net, scenario, 0, cfg, needs_raster=learned, driver=agent.name)
    episode.reset()
    agent.reset()
    # as runtime.episode.run_route: the raster drawn only for steps whose decision reads it
    wants_raster = getattr(agent, "wants_raster", None) if raster_on_demand else None
    t0 = cpu0 = 0.0
    done_at = None
    for i in range(warmup + steps):
        if i == warmup:
            t0 = time.perf_counter()
            cpu0 = time.process_time()
        decision = agent.decide(episode.inputs_for(agent))
        if wants_raster is not None:
            episode.needs_raster = bool(wants_raster())
        episode.step(decision)
        if episode.done:
            done_at = i
            break
    elapsed = time.perf_counter() - t0
    cpu = time.process_time() - cpu0
    n = (done_at - warmup + 1) if done_at is not None else steps
    episode.close()
    return {
        "mode": mode,
        "il_runtime": getattr(agent, "runtime", None),
        "defix": defix if mode.startswith("episode_defix") else None,
        "raster_on_demand": raster_on_demand,
        "vehicles": vehicles,
        "pedestrians": pedestrians,
        "steps": n,
        "steps_per_s": n / elapsed,
        "ms_per_step": 1000 * elapsed / n,
        "cpu_steps_per_s": n / cpu,
        "cpu_ms_per_step": 1000 * cpu / n,
        "alive_at_end": {},
        "mean_actors_in_context": None,
    }


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--vehicles", type=int, default=100)
    p.add_argument("--pedestrians", type=int, default=30)
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--modes", default="bare,state,control,agent")
    p.add_argument("--speed-chunk", type=int, default=10, help="IL net LSTM chunk (agent mode)")
    p.add_argument(
        "--il-runtime",
        default="auto",
        help="agent mode: comma-separated IL runtimes to time (auto, onnx, torchscript, eager)",
    )
    p.add_argument(
        "--defix",
        default="own/1",
        help="episode_defix_* modes: comma-separated CLASSIFIER/VOTE_EVERY variants to time, "
        "CLASSIFIER own (a CNN of its own) or head (on the IL features), e.g. own/1,own/5,head/5",
    )
    p.add_argument(
        "--raster-every-step",
        action="store_true",
        help="episode modes: draw the raster every step even where the agent does not read it",
    )
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "world.json")
    args = p.parse_args()
    rows = []
    runs = [
        (mode, rt, variant)
        for mode in args.modes.split(",")
        for rt in (args.il_runtime.split(",") if mode in ("agent", "episode_il") else ["auto"])
        for variant in (args.defix.split(",") if mode.startswith("episode_defix") else ["-"])
    ]
    for mode, runtime, variant in runs:
        bench = run_episode if mode.startswith("episode") else run
        extra = (
            {"speed_chunk": args.speed_chunk}
            if bench is run
            else {"defix": variant, "raster_on_demand": not args.raster_every_step}
        )
        row = bench(mode, args.vehicles, args.pedestrians, args.steps, il_runtime=runtime, **extra)
        rows.append(row)
        label = row.get("defix") or row["il_runtime"] or ""
        print(
            f"{mode:<8} {label:<11} {row['steps_per_s']:8.0f} steps/s  "
            f"{row['ms_per_step']:.3f} ms/step  "
            f"(CPU {row['cpu_steps_per_s']:.0f} steps/s)  "
            f"{row['alive_at_end']}"
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {"machine": platform.platform(), "processor": platform.processor(), "results": rows},
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
