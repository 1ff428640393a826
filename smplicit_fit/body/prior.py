"""Pose prior over the fitting joints: soft joint limits plus an independent Gaussian on each angle.

Where the numbers come from: the limits are normal active ranges of motion of adults from the
American Academy of Orthopaedic Surgeons tables (Greene & Heckman, "The Clinical Measurement of
Joint Motion", AAOS 1994), split evenly over the three spine and two neck/head segments and
widened by a few degrees. They are written per axis of the canonical frame (x left, y up, z
forward), relative to the T-pose, for the left side; the right side is the mirror image. The
Gaussian is centred on a relaxed standing pose (arms 60 degrees down from horizontal, elbows a
little bent) with a standard deviation of a quarter of each range. No motion-capture data is used:
none with free terms is shipped, so the prior is deliberately broad.

Axis-angle components are treated as if they were per-axis angles, which is exact for single-axis
motions and a fair approximation within these ranges.
"""
import math

import torch

from .joints import FITTING_JOINTS

# (x, y, z) limits in degrees for the left side and the midline, relative to the T-pose.
_LEFT_AND_MIDLINE_LIMITS = {
    "pelvis": None,  # global orientation: free
    "spine1": ((-10, 30), (-20, 20), (-15, 15)),
    "spine2": ((-10, 30), (-20, 20), (-15, 15)),
    "spine3": ((-10, 30), (-20, 20), (-15, 15)),
    "neck": ((-35, 40), (-40, 40), (-25, 25)),
    "head": ((-35, 35), (-40, 40), (-25, 25)),
    "left_hip": ((-125, 30), (-45, 45), (-30, 50)),  # x<0 flexion, z>0 abduction
    "left_knee": ((-5, 150), (-20, 20), (-8, 8)),  # x>0 flexion
    "left_ankle": ((-25, 50), (-25, 25), (-25, 25)),  # x>0 plantar flexion
    "left_foot": ((-45, 30), (-10, 10), (-10, 10)),  # toes
    "left_collar": ((-15, 15), (-20, 25), (-10, 35)),  # z>0 elevation, y<0 protraction
    "left_shoulder": ((-90, 90), (-130, 50), (-95, 95)),  # z>0 raise, y<0 forward
    "left_elbow": ((-80, 80), (-150, 5), (-15, 15)),  # y<0 flexion (forearm forward)
    "left_wrist": ((-20, 20), (-35, 35), (-80, 75)),
}
_RELAXED_MEAN_LEFT = {"left_shoulder": (0.0, 0.0, -60.0), "left_elbow": (0.0, -10.0, 0.0)}


def _mirror_range(r):
    return (-r[1], -r[0])


def _tables():
    lower, upper, mean, free = [], [], [], []
    for name in FITTING_JOINTS:
        source = name.replace("right_", "left_")
        limits = _LEFT_AND_MIDLINE_LIMITS[source]
        mu = _RELAXED_MEAN_LEFT.get(source, (0.0, 0.0, 0.0))
        if limits is None:
            limits, is_free = ((-180, 180),) * 3, True
        else:
            is_free = False
        if name.startswith("right_"):
            # Reflection x -> -x maps an axial vector (rx, ry, rz) to (rx, -ry, -rz).
            limits = (limits[0], _mirror_range(limits[1]), _mirror_range(limits[2]))
            mu = (mu[0], -mu[1], -mu[2])
        lower.append([r[0] for r in limits])
        upper.append([r[1] for r in limits])
        mean.append(list(mu))
        free.append(is_free)
    deg = math.pi / 180.0
    return (
        torch.tensor(lower) * deg,
        torch.tensor(upper) * deg,
        torch.tensor(mean) * deg,
        torch.tensor(free),
    )


class PosePrior(torch.nn.Module):
    """Negative log prior of a pose (B, J, 3) of axis-angles relative to the T-pose, canonical axes."""

    def __init__(self):
        super().__init__()
        lower, upper, mean, free = _tables()
        self.register_buffer("lower", lower)
        self.register_buffer("upper", upper)
        self.register_buffer("mean", mean)
        self.register_buffer("sigma", ((upper - lower) / 4.0).clamp_min(1e-3))
        self.register_buffer("active", (~free).float()[:, None].expand_as(lower).contiguous())

    def gaussian(self, pose: torch.Tensor) -> torch.Tensor:
        """(B,) sum of squared standardised angles over the non-root joints."""
        z = (pose - self.mean.to(pose)) / self.sigma.to(pose)
        return (z.square() * self.active.to(pose)).sum(dim=(-1, -2))

    def limits(self, pose: torch.Tensor) -> torch.Tensor:
        """(B,) sum of squared excursions (radians^2) beyond the joint limits."""
        over = torch.relu(pose - self.upper.to(pose)) + torch.relu(self.lower.to(pose) - pose)
        return (over.square() * self.active.to(pose)).sum(dim=(-1, -2))

    def forward(self, pose: torch.Tensor, limit_weight: float = 100.0) -> torch.Tensor:
        return self.gaussian(pose) + limit_weight * self.limits(pose)
