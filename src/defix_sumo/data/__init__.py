"""Data layer: the on-disk sample store (D0, DAgger parts) and its PyTorch views.

Owns: :mod:`.dataset_store` (parts D0, D1, …, crash-safe appends), :mod:`.brake_dataset` (the
torch ``Dataset``) and :mod:`.synthetic` (small made-up sets for tests and benchmarks).

May import: ``sensors`` (the raster layout) and the foundation modules. Never ``runtime`` or
``stage1``: they fill the store (``tests/test_layers.py``).
"""

from defix_sumo.data.brake_dataset import BrakeDataset, split_by_route, split_routes
from defix_sumo.data.dataset_store import (
    DEFAULT_RASTER_CHANNELS,
    DatasetError,
    DatasetStore,
    DatasetWriter,
    FieldSpec,
    PartInfo,
    make_field_specs,
)

__all__ = [
    "DEFAULT_RASTER_CHANNELS",
    "BrakeDataset",
    "DatasetError",
    "DatasetStore",
    "DatasetWriter",
    "FieldSpec",
    "PartInfo",
    "make_field_specs",
    "split_by_route",
    "split_routes",
]
