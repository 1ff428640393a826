"""The segmentation network: per-point class scores from a point's features and what its neighbourhood holds
(`features.network_input`: the features diffused over the scan's neighbour graph), through an MLP.

The graph does the spatial work once, as sparse products (precomputed graph convolutions); the network is
then cheap enough to train on a few thousand points a step drawn from many scans, and to run on every
point of a scan in well under a second. Inputs are standardised by the training set's mean and spread
(kept in the network's buffers); scores are one per label (LABELS: skin and the five garment classes).
"""
import torch
from torch import nn

from ..garment_classes import LABELS

CLASS_COUNT = len(LABELS)


class SegmentNet(nn.Module):
    """Scores (N, CLASS_COUNT) from network inputs (N, D)."""

    def __init__(self, inputs: int, width: int = 128, layers: int = 3):
        super().__init__()
        self.register_buffer("mean", torch.zeros(inputs))
        self.register_buffer("scale", torch.ones(inputs))
        stack, size = [], inputs
        for _ in range(layers):
            stack += [nn.Linear(size, width), nn.ReLU()]
            size = width
        self.body = nn.Sequential(*stack)
        self.head = nn.Linear(width, CLASS_COUNT)

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        return self.head(self.body((inputs - self.mean) / self.scale))
