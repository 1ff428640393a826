"""Global initialisation: which way the person faces (any yaw, either way up), where they stand and how tall
they are, before any gradient stage. A derivative-free search with nlopt: multi-start over yaw for both
up-axis hypotheses, then BOBYQA on (yaw, translation, height) from the best starts, minimising a trimmed
two-way Chamfer distance between the scan and the body in its rest pose."""
from dataclasses import dataclass

import nlopt
import numpy as np
import torch
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX
from scipy.spatial.transform import Rotation


@dataclass
class GlobalFit:
    orientation: np.ndarray  # (3,) axis-angle of the whole body
    translation: np.ndarray  # (3,)
    shape: np.ndarray  # (S,)
    pose: np.ndarray  # (J, 3) the rest pose with the arms raised or lowered as the scan's are
    cost: float  # trimmed Chamfer, metres
    flipped: bool  # the scan's detected up axis was upside down
    evaluations: int


FLIP_MARGIN = 0.8  # a flipped hypothesis wins only when its cost is below this share of the upright one's


def trimmed_chamfer(a_tree: cKDTree, a: np.ndarray, b: np.ndarray, keep: float = 0.85) -> float:
    """Mean of the smallest `keep` fraction of nearest distances, both ways: robust to clutter and pedestals."""
    b_tree = cKDTree(b)
    d_ab = b_tree.query(a, workers=-1)[0]
    d_ba = a_tree.query(b, workers=-1)[0]
    return float(np.mean(np.sort(d_ab)[: int(keep * len(d_ab))]) + np.mean(np.sort(d_ba)[: int(keep * len(d_ba))]))


# Shoulder elevations tried per arm (radians about the forward axis, relative to the T-pose; left side
# sign, the right mirrored): hanging, lowered, horizontal, raised, overhead.
ARM_ELEVATIONS = (-1.2, -0.8, -0.4, 0.0, 0.6, 1.2)


def _arm_search(body, rest, best, cost_of, joint_index):
    """Each arm in turn at the elevation that fits the scan best (a raised arm is far from the rest pose)."""
    pose = rest.clone()
    for side, sign in (("left", 1.0), ("right", -1.0)):
        j = joint_index[f"{side}_shoulder"]
        options = []
        for elevation in ARM_ELEVATIONS:
            trial = pose.clone()
            trial[0, j, 2] = sign * elevation
            trial[0, j, :2] = 0.0
            options.append((cost_of(trial), elevation))
        current = cost_of(pose)
        cost, elevation = min(options)
        if cost < 0.97 * current:  # only move an arm for a clear gain
            pose[0, j, 2] = sign * elevation
            pose[0, j, :2] = 0.0
    return pose


def global_fit(body, points: np.ndarray, starts: int = 12, evaluations: int = 60, seed: int = 0) -> GlobalFit:
    """Best rigid placement and height of `body` for scan points (N, 3) in the canonical frame (y up)."""
    rng = np.random.default_rng(seed)
    scan = points[rng.choice(len(points), min(3000, len(points)), replace=False)]
    scan_tree = cKDTree(scan)
    base_shape = body.default_shape()
    names = list(body.shape_names)
    height_index = names.index("height") if "height" in names else None
    rest = body.pose_preset("rest", base_shape)
    vertex_pick = np.random.default_rng(seed + 1).choice(body.num_vertices, 2000, replace=False)
    scan_height = float(np.ptp(scan[:, 1]))
    counter = {"n": 0}

    def posed(height, rotation: Rotation, arms=None):
        shape = base_shape.clone()
        if height_index is not None:
            shape[0, height_index] = float(np.clip(height, 0.0, 1.0))
        pose = rest.clone() if arms is None else arms.clone()
        pose[0, 0] = torch.as_tensor(rotation.as_rotvec(), dtype=pose.dtype)
        with torch.no_grad():
            vertices = body.forward(shape, pose).vertices[0].numpy()[vertex_pick]
        return shape, vertices

    def placed(yaw, flip, height, offset=None):
        rotation = Rotation.from_rotvec([0.0, yaw, 0.0]) * (Rotation.from_rotvec([np.pi, 0, 0]) if flip else Rotation.identity())
        shape, vertices = posed(height, rotation)
        if offset is None:  # feet on the scan's floor, centred on it
            offset = np.array([
                np.median(scan[:, 0]) - np.median(vertices[:, 0]),
                scan[:, 1].min() - vertices[:, 1].min(),
                np.median(scan[:, 2]) - np.median(vertices[:, 2]),
            ])
        counter["n"] += 1
        return trimmed_chamfer(scan_tree, scan, vertices + offset), offset, shape, rotation

    # Height: the body's height is close to linear in its height phenotype; two probes invert it.
    if height_index is not None:
        probes = []
        for h in (0.2, 0.8):
            _, v = posed(h, Rotation.identity())
            probes.append(np.ptp(v[:, 1]))
        slope = (probes[1] - probes[0]) / 0.6
        height0 = float(np.clip(0.2 + (scan_height - probes[0]) / slope, 0.0, 1.0))
    else:
        height0 = 0.5

    candidates = []
    for flip in (False, True):
        for yaw in np.linspace(0, 2 * np.pi, starts, endpoint=False):
            cost, offset, _, _ = placed(yaw, flip, height0)
            candidates.append((cost, yaw, flip, offset))
    candidates.sort(key=lambda c: c[0])
    # The reader's up axis is right for nearly every scan: turning the person over must pay clearly.
    upright = min(c[0] for c in candidates if not c[2])
    flipped = min(c[0] for c in candidates if c[2])
    keep_flip = flipped < FLIP_MARGIN * upright
    candidates = [c for c in candidates if c[2] == keep_flip]

    def placed_with(arms):
        rotation = Rotation.from_rotvec(best.orientation)
        _, vertices = posed(best.shape[height_index] if height_index is not None else 0.5, rotation, arms)
        counter["n"] += 1
        return trimmed_chamfer(scan_tree, scan, vertices + best.translation)

    best = None
    for cost, yaw, flip, offset in candidates[:3]:
        x0 = np.array([yaw, *offset, height0])

        def objective(x, grad, flip=flip):
            return placed(x[0], flip, x[4], x[1:4])[0]

        opt = nlopt.opt(nlopt.LN_BOBYQA, 5)
        opt.set_min_objective(objective)
        opt.set_lower_bounds((x0 + np.array([-0.6, -0.3, -0.3, -0.3, -0.3])).tolist())
        opt.set_upper_bounds((x0 + np.array([0.6, 0.3, 0.3, 0.3, 0.3])).tolist())
        opt.set_initial_step([0.15, 0.03, 0.03, 0.03, 0.05])
        opt.set_maxeval(evaluations)
        try:
            x = opt.optimize(x0.tolist())
        except nlopt.RoundoffLimited:
            x = x0
        x = np.asarray(x)
        final, _, shape, rotation = placed(x[0], flip, x[4], x[1:4])
        if best is None or final < best.cost:
            best = GlobalFit(rotation.as_rotvec(), np.asarray(x[1:4]), shape[0].numpy().astype(np.float64), None, final, flip, 0)
    best.pose = _arm_search(body, rest, best, lambda arms: placed_with(arms), JOINT_INDEX).numpy()[0]
    best.evaluations = counter["n"]
    return best
