"""Global initialisation: which way the person faces (any yaw, either way up), where they stand and how tall
they are, before any gradient stage. A derivative-free search with nlopt: multi-start over yaw for both
up-axis hypotheses, then BOBYQA on (yaw, translation, height) from the best starts, minimising a trimmed
two-way Chamfer distance between the scan and the body in its rest pose, the soles kept on the scan's floor.
Front and back, which that cost barely tells apart, are decided by the way the scan's toes point. Each arm is
then raised or lowered: first as the trimmed Chamfer prefers, then, where the scan reaches out farther than
that arm, to where the scan's farthest points on its side lie (`held_out_arms`)."""
from dataclasses import dataclass

import nlopt
import numpy as np
import torch
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from ..body import JOINT_INDEX
from ..body.parts import ARM_PARTS_L, ARM_PARTS_R, PART_INDEX
from .parallel import one_thread, side_by_side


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
FEET_HEIGHT = 0.12  # metres above the soles: the body's feet, where the scan's toes are looked for
SOLE_HEIGHT = 0.04  # the scan's soles: its points this close to the floor near the feet
SOLE_SLACK = 0.04  # metres the placement may lift or sink the soles from the scan's floor (shoe soles, noise)
MIN_TOE_REACH = 0.02  # metres from ankles to soles below which the feet do not tell the way a person faces


def toe_direction(scan: np.ndarray, vertices: np.ndarray, lateral: np.ndarray) -> np.ndarray | None:
    """Horizontal vector from the scan's ankles to its soles, averaged over both feet (split along the
    body's `lateral` axis) and looked for around the placed body's feet: the toes point forwards. A person's
    silhouette is nearly the same from the front and from behind; the feet are not, and they are rarely
    covered. None when the scan shows too little there to tell."""
    floor = vertices[:, 1].min()
    feet = vertices[vertices[:, 1] < floor + FEET_HEIGHT]
    lo, hi = feet.min(0) - 0.1, feet.max(0) + 0.1
    lo[1], hi[1] = floor - 0.05, floor + 0.2
    near = scan[np.all((scan > lo) & (scan < hi), axis=1)]
    if len(near) < 50:
        return None
    side = (near - feet.mean(0)) @ lateral > 0
    directions = []
    for foot in (near[side], near[~side]):
        if len(foot) < 20:
            continue
        base = foot[:, 1].min()  # each foot's own sole: one may be lifted
        soles = foot[foot[:, 1] < base + SOLE_HEIGHT]
        ankles = foot[(foot[:, 1] > base + 0.10) & (foot[:, 1] < base + 0.18)]
        if len(soles) >= 10 and len(ankles) >= 10:
            directions.append(soles.mean(0) - ankles.mean(0))
    if not directions:
        return None
    direction = np.mean(directions, axis=0)
    direction[1] = 0.0
    return direction if np.linalg.norm(direction) > MIN_TOE_REACH else None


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


REACH_MARGIN = 0.08  # metres the scan must reach out beyond the body's arm before that arm is raised to it
REACH_MISS = 0.15  # metres: farther than this from every hand position tried, the scan's extreme is no hand
REACH_ELEVATIONS = np.arange(-1.3, 1.41, 0.1)  # shoulder elevations tried (radians, relative to the T-pose)
# A side's farthest scan points: those within REACH_BAND metres of its REACH_QUANTILE, so that no stray point
# decides alone.
REACH_QUANTILE = 0.995
REACH_BAND = 0.03


def held_out_arms(pose, arm_vertices, scan, sides, lateral, up, centre):
    """Raise or lower each arm that the scan shows held out farther than `pose` holds it; the sides changed.

    The trimmed Chamfer cannot see an arm: an arm is about the share of points it trims both ways, so a
    rest-pose arm scores as well as one held out to the side in a loose sleeve, and the gradient stages then
    fold it down inside the sleeve (at body-pose's robust scale of 8 cm a hand 30 cm off pulls a twentieth
    as hard as one 5 cm off). Where the scan's farthest points along the body's lateral axis lie beyond that
    arm's reach, they are its hand: the elevation whose hand comes nearest to them (laterally and
    vertically) is taken.
    pose (J, 3), changed in place; arm_vertices(elevation) -> {side: (V_side, 3)}, both shoulders at that
    elevation (None: as in `pose`); scan (N, 3); sides: (side, sign, shoulder joint), sign +1 for the left;
    lateral, up (3,): the placed body's axes; centre (3,): its torso's centre."""
    relative = scan - centre
    current = arm_vertices(None)
    reach = {elevation: arm_vertices(elevation) for elevation in REACH_ELEVATIONS}
    changed = []
    for side, sign, joint in sides:
        out = relative @ lateral * sign
        far = relative[out >= np.quantile(out, REACH_QUANTILE) - REACH_BAND]
        target = np.array([(far @ lateral * sign).mean(), (far @ up).mean()])
        if target[0] < float(((current[side] - centre) @ lateral * sign).max()) + REACH_MARGIN:
            continue
        misses = []
        for elevation, arms in reach.items():
            arm = arms[side] - centre
            hand = arm[np.argmax(arm @ lateral * sign)]
            misses.append((float(np.hypot(hand @ lateral * sign - target[0], hand @ up - target[1])), elevation))
        miss, elevation = min(misses)
        if miss < REACH_MISS:
            pose[joint] = torch.as_tensor([0.0, 0.0, sign * elevation], dtype=pose.dtype)
            changed.append(side)
    return changed


def global_fit(body, points: np.ndarray, starts: int = 12, evaluations: int = 60, seed: int = 0) -> GlobalFit:
    """Best rigid placement and height of `body` for scan points (N, 3) in the canonical frame (y up), its
    soles on the scan's floor (a pedestal under the person is to be removed before)."""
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

    def posed(height, rotation: Rotation, arms=None, every_vertex=False):
        """Shape and vertices (the cost's sample of them, or all) of the body at `height`, turned by `rotation`."""
        shape = base_shape.clone()
        if height_index is not None:
            shape[0, height_index] = float(np.clip(height, 0.0, 1.0))
        pose = rest.clone() if arms is None else arms.clone()
        pose[0, 0] = torch.as_tensor(rotation.as_rotvec(), dtype=pose.dtype)
        with torch.no_grad():
            vertices = body.forward(shape, pose).vertices[0].numpy()
        return shape, vertices if every_vertex else vertices[vertex_pick]

    def rotation_of(yaw, flip):
        return Rotation.from_rotvec([0.0, yaw, 0.0]) * (Rotation.from_rotvec([np.pi, 0, 0]) if flip else Rotation.identity())

    def placed(yaw, flip, height, shift=(0.0, 0.0, 0.0)):
        """Cost, translation, shape and rotation of the body turned by (yaw, flip) at `height`, its feet on the
        scan's floor (its ceiling when upside down) and centred on the scan, then moved by `shift`."""
        shape, vertices = posed(height, rotation_of(yaw, flip))
        soles = scan[:, 1].max() - vertices[:, 1].max() if flip else scan[:, 1].min() - vertices[:, 1].min()
        offset = np.array([np.median(scan[:, 0]) - np.median(vertices[:, 0]), soles,
                           np.median(scan[:, 2]) - np.median(vertices[:, 2])]) + shift
        counter["n"] += 1
        return trimmed_chamfer(scan_tree, scan, vertices + offset), offset, shape, rotation_of(yaw, flip)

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

    def refine(yaw, flip):
        """BOBYQA over (yaw, shift from the anchored placement, height) from a start; (cost, x)."""
        x0 = np.array([yaw, 0.0, 0.0, 0.0, height0])

        def objective(x, grad):
            return placed(x[0], flip, x[4], x[1:4])[0]

        opt = nlopt.opt(nlopt.LN_BOBYQA, 5)
        opt.set_min_objective(objective)
        # The soles stay within SOLE_SLACK of the scan's floor: left free, a trimmed Chamfer would rather
        # shrink the body and float it mid-scan, its head and feet counted among the trimmed outliers.
        reach = np.array([0.6, 0.3, SOLE_SLACK, 0.3, 0.3])
        opt.set_lower_bounds((x0 - reach).tolist())
        opt.set_upper_bounds((x0 + reach).tolist())
        opt.set_initial_step([0.15, 0.03, 0.01, 0.03, 0.05])
        opt.set_maxeval(evaluations)
        try:
            x = np.asarray(opt.optimize(x0.tolist()))
        except nlopt.RoundoffLimited:
            x = x0
        return placed(x[0], flip, x[4], x[1:4])[0], x

    def refine_from(yaw, flip):
        def task(here):
            start = counter["n"]
            return refine(yaw, flip) + (flip, counter["n"] - start)
        return task

    # The three best starts refined side by side (each a chain of cheap evaluations that leaves the second
    # core idle); the evaluations that forked processes made are counted from their results.
    before = counter["n"]
    refined = side_by_side([refine_from(yaw, flip) for _, yaw, flip, _ in candidates[:3]])
    counter["n"] = before + sum(r[3] for r in refined)
    cost, x, flip = min((r[:3] for r in refined), key=lambda r: r[0])
    # Front or back: the best placement and the same turned round, each refined; the feet tell them apart
    # where the scan shows them, the Chamfer cost elsewhere.
    with one_thread():  # as the other refinements, so that forked or not the placement is the same
        hypotheses = [(cost, x, flip), refine(x[0] + np.pi, flip) + (flip,)]
    _, translation, _, rotation = placed(x[0], flip, x[4], x[1:4])
    vertices = posed(x[4], rotation, every_vertex=True)[1] + translation
    upright_frame = np.diag([1.0, -1.0, -1.0]) if flip else np.eye(3)  # the toes are looked for with the feet down
    lateral = upright_frame @ rotation.apply([1.0, 0.0, 0.0])  # the body's left, feet down
    toes = toe_direction(points @ upright_frame, vertices @ upright_frame, lateral)
    if toes is not None:
        toes = toes @ upright_frame
        cost, x, flip = max(hypotheses, key=lambda h: float(rotation_of(h[1][0], h[2]).apply([0.0, 0.0, 1.0]) @ toes))
    else:
        cost, x, flip = min(hypotheses, key=lambda h: h[0])
    final, translation, shape, rotation = placed(x[0], flip, x[4], x[1:4])
    best = GlobalFit(rotation.as_rotvec(), translation, shape[0].numpy().astype(np.float64), None, final, flip, 0)
    arms = _arm_search(body, rest, best, lambda arms: placed_with(arms), JOINT_INDEX)
    arm_index = {"left": np.flatnonzero(np.isin(body.part_labels, ARM_PARTS_L)),
                 "right": np.flatnonzero(np.isin(body.part_labels, ARM_PARTS_R))}
    sides = (("left", 1.0, JOINT_INDEX["left_shoulder"]), ("right", -1.0, JOINT_INDEX["right_shoulder"]))
    as_searched = posed(x[4], rotation, arms, every_vertex=True)[1] + translation
    counter["n"] += 1

    def arm_vertices(elevation):
        """Each side's arm vertices, with both shoulders at `elevation` (None: as the arm search left them)."""
        vertices = as_searched
        if elevation is not None:
            trial = arms.clone()
            for _, sign, joint in sides:
                trial[0, joint] = torch.as_tensor([0.0, 0.0, sign * elevation], dtype=trial.dtype)
            vertices = posed(x[4], rotation, trial, every_vertex=True)[1] + translation
            counter["n"] += 1
        return {side: vertices[index] for side, index in arm_index.items()}

    torso = as_searched[body.part_labels == PART_INDEX["torso"]]
    held_out_arms(arms[0], arm_vertices, scan, sides, rotation.apply([1.0, 0.0, 0.0]), rotation.apply([0.0, 1.0, 0.0]),
                  torso.mean(0))
    best.pose = arms.numpy()[0]
    best.evaluations = counter["n"]
    return best
