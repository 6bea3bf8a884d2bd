"""JSON schemas of the episode log's channels.

Channels that Foxglove can draw use its well-known schemas (``foxglove.SceneUpdate``, ...), which
are vendored verbatim from ``@foxglove/schemas`` in ``foxglove_schemas/`` so that the file written
is exactly what Foxglove expects and the tests can validate against the same bytes. Everything
DeFIX-specific (ego controls, reward terms, infractions, ...) has no Foxglove counterpart and gets
its own ``defix.*`` schema defined here, so Foxglove's raw-message and plot panels still know the
field names and the later mini-scenario stage has a documented contract to read.
"""

from __future__ import annotations

import json
import logging
from functools import cache
from importlib import resources
from typing import Any

logger = logging.getLogger(__name__)

FOXGLOVE_SCHEMAS_VERSION = "2.1.0"
"""Version of the npm package ``@foxglove/schemas`` the files in ``foxglove_schemas/`` came from."""

FOXGLOVE_SCHEMA_NAMES = (
    "foxglove.CompressedImage",
    "foxglove.SceneUpdate",
    "foxglove.SceneEntity",
    "foxglove.FrameTransform",
    "foxglove.Log",
)
"""Top-level Foxglove schemas the recorder writes (or that nest into one it writes)."""

_NUMBER = {"type": "number"}
_STRING = {"type": "string"}
_INT = {"type": "integer"}

EGO_STATE_SCHEMA: dict[str, Any] = {
    "title": "defix.EgoState",
    "description": "The ego at one simulation step: pose, controls, lane and route progress.",
    "type": "object",
    "properties": {
        "time_s": {**_NUMBER, "description": "SUMO simulation time [s]"},
        "step": {**_INT, "description": "Simulation step index"},
        "pose": {
            "type": "object",
            "description": "Footprint centre in SUMO network coordinates; yaw CCW from +x",
            "properties": {"x": _NUMBER, "y": _NUMBER, "yaw": _NUMBER},
            "required": ["x", "y", "yaw"],
        },
        "speed": {**_NUMBER, "description": "Speed [m/s]"},
        "length": {**_NUMBER, "description": "Vehicle length [m]"},
        "width": {**_NUMBER, "description": "Vehicle width [m]"},
        "controls": {
            "type": "object",
            "description": "Commanded controls of this step (the ego state's when none was given)",
            "properties": {"steer": _NUMBER, "throttle": _NUMBER, "brake": _NUMBER},
            "required": ["steer", "throttle", "brake"],
        },
        "lane": {
            "type": "object",
            "description": "SUMO lane the ego was mapped onto ('' when off-road)",
            "properties": {"lane_id": _STRING, "edge_id": _STRING, "lateral_offset_m": _NUMBER},
            "required": ["lane_id", "edge_id", "lateral_offset_m"],
        },
        "route": {
            "type": "object",
            "description": "Progress along the route polyline",
            "properties": {
                "progress_m": _NUMBER,
                "length_m": _NUMBER,
                "fraction": {**_NUMBER, "description": "progress_m / length_m (0 if no length)"},
                "distance_to_route_m": _NUMBER,
                "on_route_lanes": {"type": "boolean"},
            },
            "required": ["progress_m", "length_m", "fraction", "distance_to_route_m"],
        },
        "next_tls": {
            "description": "Next traffic light on the ego's path, or null",
            "oneOf": [
                {"type": "null"},
                {
                    "type": "object",
                    "properties": {
                        "tls_id": _STRING,
                        "link_index": _INT,
                        "distance_m": _NUMBER,
                        "state": _STRING,
                    },
                    "required": ["tls_id", "link_index", "distance_m", "state"],
                },
            ],
        },
        "num_actors": {**_INT, "description": "Actors within the context radius"},
    },
    "required": ["time_s", "step", "pose", "speed", "controls", "lane", "route"],
}

REWARD_SCHEMA: dict[str, Any] = {
    "title": "defix.Reward",
    "description": "Reward of one step: the total and the named terms it is the sum of.",
    "type": "object",
    "properties": {
        "time_s": _NUMBER,
        "step": _INT,
        "total": {**_NUMBER, "description": "Sum of terms (or the caller's explicit 'total')"},
        "terms": {
            "type": "object",
            "description": "Term name -> value",
            "additionalProperties": _NUMBER,
        },
    },
    "required": ["time_s", "total", "terms"],
}

_ACTOR_DETAIL = {
    "type": "object",
    "description": "An ActorState as a dict (actor_id, kind, x, y, yaw, speed, length, width, "
    "role, lane_id)",
    "properties": {
        "actor_id": _STRING,
        "kind": _STRING,
        "x": _NUMBER,
        "y": _NUMBER,
        "yaw": _NUMBER,
        "speed": _NUMBER,
        "length": _NUMBER,
        "width": _NUMBER,
        "role": _STRING,
        "lane_id": _STRING,
    },
    "required": ["actor_id", "kind", "x", "y", "yaw", "speed", "length", "width"],
}

INFRACTION_SCHEMA: dict[str, Any] = {
    "title": "defix.Infraction",
    "description": "One infraction of the ego, with what is needed to rebuild the situation.",
    "type": "object",
    "properties": {
        "type": {**_STRING, "description": "One of defix_sumo.sim.state.INFRACTION_TYPES"},
        "time_s": _NUMBER,
        "x": _NUMBER,
        "y": _NUMBER,
        "other": {**_STRING, "description": "Other actor (collisions), tls id (red_light) or ''"},
        "details": {
            "type": "object",
            "description": (
                "Free-form, merged from Infraction.details and the recorder call's extra dict. "
                "The recorder fills these documented keys when absent: 'sumo_time_s', 'step', "
                "'ego' (EgoState dict), 'actors' (scenario actors, i.e. role != background, plus "
                "the 'other' actor, as ActorState dicts), 'other_state' (the other actor's dict "
                "or null), 'route_id', 'route_progress_m', 'route_length_m', 'seed'."
            ),
            "properties": {
                "sumo_time_s": _NUMBER,
                "step": _INT,
                "ego": {"type": "object"},
                "actors": {"type": "array", "items": _ACTOR_DETAIL},
                "other_state": {"oneOf": [{"type": "null"}, _ACTOR_DETAIL]},
                "route_id": _STRING,
                "route_progress_m": _NUMBER,
                "route_length_m": _NUMBER,
                "seed": {"type": ["integer", "null"]},
            },
            "additionalProperties": True,
        },
    },
    "required": ["type", "time_s", "x", "y", "other", "details"],
}

ROUTE_INFO_SCHEMA: dict[str, Any] = {
    "title": "defix.RouteInfo",
    "description": "What was run: route, agent, seed and the SUMO inputs; written once.",
    "type": "object",
    "properties": {
        "route_id": _STRING,
        "route_set": _STRING,
        "agent": _STRING,
        "seed": {"type": ["integer", "null"]},
        "net_file": _STRING,
        "route_file": _STRING,
        "waypoints": {
            "type": "array",
            "description": "Route polyline as [x, y] pairs in network coordinates",
            "items": {"type": "array", "items": _NUMBER, "minItems": 2, "maxItems": 3},
        },
        "length_m": {**_NUMBER, "description": "Route length [m]"},
    },
    "required": ["route_id", "route_set", "agent", "seed", "net_file", "route_file"],
    "additionalProperties": True,
}

POLICY_SCHEMA: dict[str, Any] = {
    "title": "defix.Policy",
    "description": "Which policy drove this step and its high-level decision.",
    "type": "object",
    "properties": {
        "time_s": _NUMBER,
        "name": {**_STRING, "description": "Active policy (e.g. base agent or a DeFIX expert)"},
        "brake": {
            "type": ["boolean", "number", "null"],
            "description": "Decision to brake (flag or strength)",
        },
        "lane_shift": {
            "type": ["number", "null"],
            "description": "Decided lateral shift (lanes or metres, left positive)",
        },
    },
    "required": ["time_s", "name"],
    "additionalProperties": True,
}

ROUTE_RESULT_SCHEMA: dict[str, Any] = {
    "title": "defix.RouteResult",
    "description": "Final scores of the route, written once at the end.",
    "type": "object",
    "properties": {
        "time_s": _NUMBER,
        "rc": {**_NUMBER, "description": "Route completion [0, 100]"},
        "is": {**_NUMBER, "description": "Infraction score (penalty multiplier) [0, 1]"},
        "ds": {**_NUMBER, "description": "Driving score = rc * is"},
        "termination": {**_STRING, "description": "Why the route ended"},
    },
    "required": ["rc", "is", "ds", "termination"],
    "additionalProperties": True,
}

_POSE = {"x": _NUMBER, "y": _NUMBER, "yaw": _NUMBER}
SURROUNDINGS_SCHEMA: dict[str, Any] = {
    "title": "defix.Surroundings",
    "description": (
        "Every background vehicle and walker near the ego as SUMO held it, and every signal's "
        "phase: what a mini-scenario mined here re-inserts (defix_sumo.sim.surroundings)."
    ),
    "type": "object",
    "properties": {
        "time_s": _NUMBER,
        "ego_x": _NUMBER,
        "ego_y": _NUMBER,
        "ego_progress_m": {**_NUMBER, "description": "Ego's arc length along its route [m]"},
        "vehicles": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "id": _STRING,
                    "type": {**_STRING, "description": "SUMO vType"},
                    "lane": {**_STRING, "description": "SUMO lane id (':...' in a junction)"},
                    "lane_pos_m": {**_NUMBER, "description": "Front bumper along the lane [m]"},
                    "speed_mps": _NUMBER,
                    "route": {"type": "array", "items": _STRING},
                    **_POSE,
                },
                "required": ["id", "type", "lane", "lane_pos_m", "speed_mps", "route"],
            },
        },
        "walkers": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "id": _STRING,
                    "type": _STRING,
                    "edge": _STRING,
                    "pos_m": _NUMBER,
                    "speed_mps": _NUMBER,
                    "walk": {"type": "array", "items": _STRING},
                    "arrival_pos_m": _NUMBER,
                    **_POSE,
                },
                "required": ["id", "type", "edge", "pos_m", "speed_mps", "walk"],
            },
        },
        "signals": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "id": _STRING,
                    "program": _STRING,
                    "phase": _INT,
                    "remaining_s": {**_NUMBER, "description": "Time to the next switch [s]"},
                    "state": {**_STRING, "description": "Red/yellow/green string"},
                },
                "required": ["id", "program", "phase", "remaining_s", "state"],
            },
        },
        "skipped": {"type": "array", "items": _STRING},
    },
    "required": ["time_s", "ego_x", "ego_y", "ego_progress_m", "vehicles", "walkers", "signals"],
}

DEFIX_SCHEMAS: dict[str, dict[str, Any]] = {
    s["title"]: s
    for s in (
        EGO_STATE_SCHEMA,
        REWARD_SCHEMA,
        INFRACTION_SCHEMA,
        ROUTE_INFO_SCHEMA,
        POLICY_SCHEMA,
        ROUTE_RESULT_SCHEMA,
        SURROUNDINGS_SCHEMA,
    )
}
"""Our own schemas by name."""


@cache
def foxglove_schema_bytes(name: str) -> bytes:
    """Return the vendored schema file of ``name`` (e.g. ``"foxglove.Log"``) unchanged.

    The bytes are written into the MCAP schema record as-is, so Foxglove sees the upstream text.

    Raises:
        KeyError: ``name`` is not vendored.
    """
    res = resources.files("defix_sumo.record").joinpath("foxglove_schemas", f"{name}.json")
    try:
        return res.read_bytes()
    except FileNotFoundError as exc:
        raise KeyError(f"Foxglove schema {name!r} is not vendored in foxglove_schemas/") from exc


def foxglove_schema(name: str) -> dict[str, Any]:
    """Return the vendored Foxglove schema ``name`` as a dict (for validation)."""
    return json.loads(foxglove_schema_bytes(name))


def schema_bytes(name: str) -> bytes:
    """Return the schema data to write for ``name``, Foxglove's or ours."""
    if name in DEFIX_SCHEMAS:
        return json.dumps(DEFIX_SCHEMAS[name], separators=(",", ":")).encode()
    return foxglove_schema_bytes(name)


def schema_dict(name: str) -> dict[str, Any]:
    """Return the schema ``name`` as a dict, Foxglove's or ours."""
    if name in DEFIX_SCHEMAS:
        return DEFIX_SCHEMAS[name]
    return foxglove_schema(name)
