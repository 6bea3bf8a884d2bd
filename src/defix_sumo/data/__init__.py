"""Data layer: the on-disk sample store (D0, DAgger parts) and its PyTorch views."""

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
