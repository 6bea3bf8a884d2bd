"""The imitation-learning brake network of DeFIX, sized for a CPU and a bird's-eye raster.

The paper's net is ResNet-50 (pretrained) on a 400×300 RGB camera image → 512, target waypoint →
FC+ReLU → 64, speed history → LSTM(hidden 128) → 128, concatenated (704) → 64 → 64 → 64 → 1 with a
sigmoid. Here the input is a semantic raster, so a small CNN trained from scratch replaces the
ResNet (a pretrained ImageNet backbone brings nothing to one-hot map channels and costs ~100× the
compute): five strided conv layers with BatchNorm and ReLU, pooled to a coarse grid, → 512.
Everything after the backbone keeps the paper's sizes.

LSTM interpretation: the paper says "hidden size 128 and sequential input size 120". We read that
as a *sequence* of 120 time steps with one feature (the speed) each, which is what an LSTM adds
over an MLP; the alternative (one step with a 120-vector) would make the LSTM a gated MLP.

Normalisation lives in the module so the agent can feed raw sensor values: a uint8 raster is
divided by 255 (a float raster is taken as already in [0, 1], which is what
:class:`~defix_sumo.data.BrakeDataset` returns), the target by :data:`TARGET_SCALE_M` and speeds by
:data:`SPEED_SCALE_MPS`.
"""

from __future__ import annotations

import copy
import logging

import torch
from torch import nn
from torch.nn.utils.fusion import fuse_conv_bn_eval

logger = logging.getLogger(__name__)

KIND = "il_brake_net"
"""Checkpoint kind of :class:`BrakeNet`."""

TARGET_SCALE_M = 20.0
"""Target waypoints are divided by this [m] (near waypoints lie within ~4–20 m)."""
SPEED_SCALE_MPS = 10.0
"""Speeds are divided by this [m/s] (urban speeds 0–15 m/s)."""

IMAGE_FEATURES = 512
TARGET_FEATURES = 64
SPEED_FEATURES = 128
CONCAT_FEATURES = IMAGE_FEATURES + TARGET_FEATURES + SPEED_FEATURES  # 704


def _conv_block(c_in: int, c_out: int, kernel: int, stride: int, padding: int) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, kernel_size=kernel, stride=stride, padding=padding, bias=False),
        nn.BatchNorm2d(c_out),
        nn.ReLU(inplace=True),
    )


class BrakeNet(nn.Module):
    """Brake classifier: raster + target waypoint + speed history → one brake logit.

    Args:
        in_channels: raster channels C.
        image_size: raster side H (= W) in pixels, or ``(H, W)``; the backbone pools globally, so
            any size works, but the checkpoint records it to reject mismatched sensors.
        speed_len: speed-history length (steps).
        widths: output channels of the conv layers: a 4×4 stride-4 stem, then 3×3 stride-2
            layers.
        pool_grid: the last feature map is average-pooled to ``pool_grid × pool_grid`` cells
            (not 1×1) so the head still knows *where* a vehicle is (ahead of the ego vs beside
            it), which a fully global pool would have to recover from padding effects.
        speed_chunk: speeds per LSTM time step. 1 is the paper's literal reading: 120 steps of
            one feature. Larger values (dividing ``speed_len``) shorten the recurrence; the
            training configs use 10 (12 steps of 10 speeds, a quarter of the LSTM's latency:
            0.29 vs 1.08 ms at batch 1).
        speed_window: how many of the newest speeds the net may use (``None`` = all
            ``speed_len``, the paper). Older entries are replaced by the oldest speed inside the
            window, so the LSTM keeps the paper's input length; ``1`` feeds the current speed
            only. Why: the expert's brake rules depend on the current speed alone, while a
            history that shows the ego *slowing down* is a near-perfect proxy for "the expert is
            braking" in the data: a net that reads it learns "keep braking once slowing" and
            never starts braking at speed (the inertia problem of behaviour cloning; Codevilla
            et al., ICCV 2019).
        speed_dropout: in training, the whole speed branch (its 128 features) of a sample is
            zeroed with this probability (inverted dropout), so the head must also decide
            from the image and target alone (CILRS's remedy for the same problem).
    """

    def __init__(
        self,
        in_channels: int,
        image_size: int | tuple[int, int] | list[int],
        speed_len: int = 120,
        widths: tuple[int, ...] | list[int] = (16, 32, 64, 128, 128),
        pool_grid: int = 2,
        speed_chunk: int = 1,
        speed_window: int | None = None,
        speed_dropout: float = 0.0,
    ) -> None:
        super().__init__()
        self.in_channels = int(in_channels)
        if isinstance(image_size, int):
            self.image_size: tuple[int, int] = (int(image_size), int(image_size))
        else:
            h, w = image_size
            self.image_size = (int(h), int(w))
        self.speed_len = int(speed_len)
        self.widths = tuple(int(w) for w in widths)
        self.pool_grid = int(pool_grid)
        self.speed_chunk = int(speed_chunk)
        if not self.widths:
            raise ValueError("widths must name at least one conv layer")
        if self.speed_chunk < 1 or self.speed_len % self.speed_chunk:
            raise ValueError(f"speed_chunk {speed_chunk} must divide speed_len {speed_len}")
        self.speed_window = None if speed_window is None else int(speed_window)
        if self.speed_window is not None and not 1 <= self.speed_window <= self.speed_len:
            raise ValueError(f"speed_window must be in [1, {self.speed_len}]: {speed_window}")
        self.speed_dropout = float(speed_dropout)
        if not 0.0 <= self.speed_dropout < 1.0:
            raise ValueError(f"speed_dropout must be in [0, 1): {speed_dropout}")

        # The stem's 4×4 kernel (> 3) also keeps PyTorch on its oneDNN convolution at batch 1,
        # which is ~3× faster on CPU than the fallback it picks for small 3×3 convs.
        layers: list[nn.Module] = [_conv_block(self.in_channels, self.widths[0], 4, 4, 0)]
        c = self.widths[0]
        for w in self.widths[1:]:
            layers.append(_conv_block(c, w, 3, 2, 1))
            c = w
        self.backbone = nn.Sequential(*layers, nn.AdaptiveAvgPool2d(self.pool_grid), nn.Flatten())
        self.image_fc = nn.Sequential(
            nn.Linear(c * self.pool_grid**2, IMAGE_FEATURES), nn.ReLU(inplace=True)
        )
        self.target_fc = nn.Sequential(nn.Linear(2, TARGET_FEATURES), nn.ReLU(inplace=True))
        self.speed_lstm = nn.LSTM(
            input_size=self.speed_chunk, hidden_size=SPEED_FEATURES, batch_first=True
        )
        self.head = nn.Sequential(
            nn.Linear(CONCAT_FEATURES, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, 1),
        )

    @property
    def init_kwargs(self) -> dict:
        """Constructor arguments, stored in checkpoints to rebuild the net."""
        return {
            "in_channels": self.in_channels,
            "image_size": list(self.image_size),
            "speed_len": self.speed_len,
            "widths": list(self.widths),
            "pool_grid": self.pool_grid,
            "speed_chunk": self.speed_chunk,
            "speed_window": self.speed_window,
            "speed_dropout": self.speed_dropout,
        }

    def features(
        self, raster: torch.Tensor, target: torch.Tensor, speed_hist: torch.Tensor
    ) -> torch.Tensor:
        """Return the 704-d concatenation (image 512 | target 64 | speed 128).

        Args:
            raster: ``[B, C, H, W]`` uint8 (0–255) or float (0–1).
            target: ``[B, 2]`` target waypoint in the ego frame [m].
            speed_hist: ``[B, L]`` speeds, oldest first [m/s].
        """
        if raster.dim() != 4 or raster.shape[1] != self.in_channels:
            raise ValueError(
                f"raster must be [B, {self.in_channels}, H, W], got {tuple(raster.shape)}"
            )
        if raster.dtype == torch.uint8:
            raster = raster.float().mul_(1.0 / 255.0)
        img = self.image_fc(self.backbone(raster))
        tgt = self.target_fc(target.float() / TARGET_SCALE_M)
        if speed_hist.dim() != 2 or speed_hist.shape[1] != self.speed_len:
            raise ValueError(
                f"speed_hist must be [B, {self.speed_len}], got {tuple(speed_hist.shape)}"
            )
        speeds = speed_hist.float() / SPEED_SCALE_MPS
        window = self.speed_window
        if window is not None and window < self.speed_len:
            recent = speeds[:, self.speed_len - window :]
            older = recent[:, :1].expand(-1, self.speed_len - window)
            speeds = torch.cat([older, recent], dim=1)
        seq = speeds.reshape(speeds.shape[0], self.speed_len // self.speed_chunk, self.speed_chunk)
        _, (h_n, _) = self.speed_lstm(seq)
        speed_features = h_n[-1]
        if self.training and self.speed_dropout > 0.0:
            keep = torch.rand(speed_features.shape[0], 1, device=speed_features.device)
            keep = (keep >= self.speed_dropout).to(speed_features.dtype)
            speed_features = speed_features * keep / (1.0 - self.speed_dropout)
        return torch.cat([img, tgt, speed_features], dim=1)

    def forward(
        self, raster: torch.Tensor, target: torch.Tensor, speed_hist: torch.Tensor
    ) -> torch.Tensor:
        """Return brake logits ``[B]`` (apply a sigmoid for probabilities)."""
        return self.head(self.features(raster, target, speed_hist)).squeeze(-1)

    def for_inference(self) -> BrakeNet:
        """An eval-only copy that predicts the same (to float rounding), faster on a CPU.

        Each BatchNorm is folded into the conv before it: five fewer ops a forward, which at
        batch 1 on a CPU are pure overhead. (Channels-last memory format was tried and is slower
        here: PyTorch keeps its slow path for the small 3×3 convs and adds format copies.)
        Not for training: the folded BatchNorm no longer learns.
        """
        net = copy.deepcopy(self).eval()
        for block in net.backbone:
            if isinstance(block, nn.Sequential) and len(block) >= 2:
                conv, bn = block[0], block[1]
                if isinstance(conv, nn.Conv2d) and isinstance(bn, nn.BatchNorm2d):
                    block[0] = fuse_conv_bn_eval(conv, bn)
                    block[1] = nn.Identity()
        return net

    @torch.no_grad()
    def predict_proba(
        self, raster: torch.Tensor, target: torch.Tensor, speed_hist: torch.Tensor
    ) -> torch.Tensor:
        """Return brake probabilities ``[B]`` in [0, 1] (no gradients)."""
        return torch.sigmoid(self.forward(raster, target, speed_hist))
