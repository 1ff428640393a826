"""Global initialisation: which way the person faces (any yaw, either way up), where they stand and how tall
they are, before any gradient stage. A derivative-free search with nlopt: multi-start over yaw for both
up-axis hypotheses, then BOBYQA on (yaw, translation, height) from the best starts, minimising a trimmed
two-way Chamfer distance between the scan and the body in its rest pose, the soles kept on the scan's floor.
Front and back, which that cost barely tells apart, are decided by the way the scan's toes point. Each arm is
then raised or lowered: first as the trimmed Chamfer prefers, then, where the scan reaches out farther than
that arm, to where the scan's farthest points on its side lie (`held_out_arms`)."""
from dataclasses import dataclass
from typing import NamedTuple

import nlopt
import numpy as np
import torch
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from ..body import JOINT_INDEX
from ..body.parts import ARM_PARTS_L, ARM_PARTS_R, PART_INDEX
from ..body.skinning import QUERY_WORKERS
from ..geometry.transforms import HALF_TURN_X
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
    d_ab = b_tree.query(a, workers=QUERY_WORKERS)[0]
    d_ba = a_tree.query(b, workers=QUERY_WORKERS)[0]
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


REACH_ELEVATIONS = np.arange(-1.3, 1.41, 0.1)  # shoulder elevations tried (radians, relative to the T-pose)
# A side's farthest scan points: those within REACH_BAND metres of its REACH_QUANTILE, so that no stray point
# decides alone.
REACH_QUANTILE = 0.995
REACH_BAND = 0.03


def held_out_arms(pose, arm_vertices, scan, sides, lateral, up, centre, reach_margin=0.08, reach_miss=0.15):
    """Raise or lower each arm that the scan shows held out farther than `pose` holds it; the sides changed.

    The trimmed Chamfer cannot see an arm: an arm is about the share of points it trims both ways, so a
    rest-pose arm scores as well as one held out to the side in a loose sleeve, and the gradient stages then
    fold it down inside the sleeve (at body-pose's robust scale of 8 cm a hand 30 cm off pulls a twentieth
    as hard as one 5 cm off). Where the scan's farthest points along the body's lateral axis lie beyond that
    arm's reach, they are its hand: the elevation whose hand comes nearest to them (laterally and
    vertically) is taken.
    pose (J, 3), changed in place; arm_vertices(elevation) -> {side: (V_side, 3)}, both shoulders at that
    elevation (None: as in `pose`); scan (N, 3); sides: (side, sign, shoulder joint), sign +1 for the left;
    lateral, up (3,): the placed body's axes; centre (3,): its torso's centre; reach_margin: metres the scan
    must reach beyond the arm before the arm is moved; reach_miss: metres from every hand tried beyond which
    the scan's extreme is no hand."""
    relative = scan - centre
    current = arm_vertices(None)
    reach = {elevation: arm_vertices(elevation) for elevation in REACH_ELEVATIONS}
    changed = []
    for side, sign, joint in sides:
        out = relative @ lateral * sign
        far = relative[out >= np.quantile(out, REACH_QUANTILE) - REACH_BAND]
        target = np.array([(far @ lateral * sign).mean(), (far @ up).mean()])
        if target[0] < float(((current[side] - centre) @ lateral * sign).max()) + reach_margin:
            continue
        misses = []
        for elevation, arms in reach.items():
            arm = arms[side] - centre
            hand = arm[np.argmax(arm @ lateral * sign)]
            misses.append((float(np.hypot(hand @ lateral * sign - target[0], hand @ up - target[1])), elevation))
        miss, elevation = min(misses)
        if miss < reach_miss:
            pose[joint] = torch.as_tensor([0.0, 0.0, sign * elevation], dtype=pose.dtype)
            changed.append(side)
    return changed


class Placement(NamedTuple):
    """The local search's variables (BOBYQA's vector, packed and unpacked here only): the yaw (radians about
    the vertical), a shift (metres) from the placement anchored on the scan's floor and centre, and the
    height phenotype."""

    yaw: float
    shift_x: float = 0.0
    shift_y: float = 0.0
    shift_z: float = 0.0
    height: float = 0.5

    @property
    def shift(self) -> np.ndarray:
        return np.array([self.shift_x, self.shift_y, self.shift_z])

    def vector(self) -> np.ndarray:
        return np.array(self, dtype=np.float64)

    @classmethod
    def from_vector(cls, x) -> "Placement":
        return cls(*(float(v) for v in x))


# How far BOBYQA may move each variable from its start, and its first steps. The soles stay within
# SOLE_SLACK of the scan's floor: left free, a trimmed Chamfer would rather shrink the body and float it
# mid-scan, its head and feet counted among the trimmed outliers.
SEARCH_REACH = Placement(0.6, 0.3, SOLE_SLACK, 0.3, 0.3)
SEARCH_STEP = Placement(0.15, 0.03, 0.01, 0.03, 0.05)
REFINED_STARTS = 3  # the best yaw starts refined by BOBYQA


class PlacementSearch:
    """The body in its rest pose (arms as searched) at a height and turn, scored against a sample of the scan
    by the trimmed Chamfer; counts its body evaluations."""

    def __init__(self, body, points: np.ndarray, seed: int):
        rng = np.random.default_rng(seed)
        self.body = body
        self.scan = points[rng.choice(len(points), min(3000, len(points)), replace=False)]
        self.scan_tree = cKDTree(self.scan)
        self.base_shape = body.default_shape()
        names = list(body.shape_names)
        self.height_index = names.index("height") if "height" in names else None
        self.rest = body.pose_preset("rest", self.base_shape)
        self.vertex_pick = np.random.default_rng(seed + 1).choice(body.num_vertices, 2000, replace=False)
        self.evaluations = 0

    def posed(self, height, rotation: Rotation, arms=None, every_vertex=False):
        """Shape and vertices (the cost's sample of them, or all) of the body at `height`, turned by `rotation`."""
        shape = self.base_shape.clone()
        if self.height_index is not None:
            shape[0, self.height_index] = float(np.clip(height, 0.0, 1.0))
        pose = self.rest.clone() if arms is None else arms.clone()
        pose[0, 0] = torch.as_tensor(rotation.as_rotvec(), dtype=pose.dtype)
        with torch.no_grad():
            vertices = self.body.forward(shape, pose).vertices[0].numpy()
        return shape, vertices if every_vertex else vertices[self.vertex_pick]

    @staticmethod
    def rotation_of(yaw, flip) -> Rotation:
        upside_down = Rotation.from_rotvec([np.pi, 0, 0]) if flip else Rotation.identity()
        return Rotation.from_rotvec([0.0, yaw, 0.0]) * upside_down

    def placed(self, at: Placement, flip: bool):
        """Cost, translation, shape and rotation of the body at `at`: turned by (yaw, flip), its feet on the
        scan's floor (its ceiling when upside down) and centred on the scan, then shifted."""
        scan = self.scan
        shape, vertices = self.posed(at.height, self.rotation_of(at.yaw, flip))
        soles = scan[:, 1].max() - vertices[:, 1].max() if flip else scan[:, 1].min() - vertices[:, 1].min()
        offset = np.array([np.median(scan[:, 0]) - np.median(vertices[:, 0]), soles,
                           np.median(scan[:, 2]) - np.median(vertices[:, 2])]) + at.shift
        self.evaluations += 1
        return trimmed_chamfer(self.scan_tree, scan, vertices + offset), offset, shape, self.rotation_of(at.yaw, flip)

    def cost(self, at: Placement, flip: bool) -> float:
        return self.placed(at, flip)[0]

    def initial_height(self) -> float:
        """The height phenotype whose body is as tall as the scan: the body's height is close to linear in it,
        and two probes invert it."""
        if self.height_index is None:
            return 0.5
        probes = [np.ptp(self.posed(h, Rotation.identity())[1][:, 1]) for h in (0.2, 0.8)]
        slope = (probes[1] - probes[0]) / 0.6
        return float(np.clip(0.2 + (float(np.ptp(self.scan[:, 1])) - probes[0]) / slope, 0.0, 1.0))

    def refine(self, start: Placement, flip: bool, evaluations: int):
        """BOBYQA over the placement's variables from `start`; (cost, placement)."""
        x0 = start.vector()
        opt = nlopt.opt(nlopt.LN_BOBYQA, len(x0))
        opt.set_min_objective(lambda x, grad: self.cost(Placement.from_vector(x), flip))
        opt.set_lower_bounds((x0 - SEARCH_REACH.vector()).tolist())
        opt.set_upper_bounds((x0 + SEARCH_REACH.vector()).tolist())
        opt.set_initial_step(SEARCH_STEP.vector().tolist())
        opt.set_maxeval(evaluations)
        try:
            x = np.asarray(opt.optimize(x0.tolist()))
        except nlopt.RoundoffLimited:
            x = x0
        found = Placement.from_vector(x)
        return self.cost(found, flip), found


def global_fit(body, points: np.ndarray, starts: int = 12, evaluations: int = 60, seed: int = 0,
               flip_margin: float = 0.8, reach_margin: float = 0.08, reach_miss: float = 0.15) -> GlobalFit:
    """Best rigid placement and height of `body` for scan points (N, 3) in the canonical frame (y up), its
    soles on the scan's floor (a pedestal under the person is to be removed before). starts: yaw starts per
    up-axis hypothesis; evaluations: BOBYQA's per refined start; flip_margin: turning the person over must
    bring the cost below this share of the upright cost; reach_margin, reach_miss: `held_out_arms`."""
    search = PlacementSearch(body, points, seed)
    height = search.initial_height()
    candidates, flip = _ranked_starts(search, starts, height, flip_margin)
    cost, at = _refine_best(search, candidates, flip, evaluations)
    cost, at, flip = _front_or_back(search, points, cost, at, flip, height, evaluations)
    final, translation, shape, rotation = search.placed(at, flip)
    best = GlobalFit(rotation.as_rotvec(), translation, shape[0].numpy().astype(np.float64), None, final, flip, 0)
    arms = _place_arms(search, best, at.height, rotation, translation, reach_margin, reach_miss)
    best.pose = arms.numpy()[0]
    best.evaluations = search.evaluations
    return best


def _ranked_starts(search: PlacementSearch, starts: int, height: float, flip_margin: float):
    """The yaw starts of the kept up-axis hypothesis, best first, and whether it is upside down. The reader's
    up axis is right for nearly every scan: turning the person over must pay clearly."""
    candidates = []
    for flip in (False, True):
        for yaw in np.linspace(0, 2 * np.pi, starts, endpoint=False):
            candidates.append((search.cost(Placement(yaw, height=height), flip), Placement(yaw, height=height), flip))
    candidates.sort(key=lambda c: c[0])
    upright = min(c[0] for c in candidates if not c[2])
    flipped = min(c[0] for c in candidates if c[2])
    keep_flip = flipped < flip_margin * upright
    return [c[1] for c in candidates if c[2] == keep_flip], keep_flip


def _refine_best(search: PlacementSearch, candidates: list, flip: bool, evaluations: int):
    """The best starts refined side by side (each a chain of cheap evaluations that leaves the second core
    idle); the evaluations that forked processes made are counted from their results. (cost, placement)."""
    def refine_from(start):
        def task(here):
            before = search.evaluations
            return search.refine(start, flip, evaluations) + (search.evaluations - before,)
        return task

    before = search.evaluations
    refined = side_by_side([refine_from(start) for start in candidates[:REFINED_STARTS]])
    search.evaluations = before + sum(r[2] for r in refined)
    return min((r[:2] for r in refined), key=lambda r: r[0])


def _front_or_back(search: PlacementSearch, points, cost, at: Placement, flip: bool, height: float, evaluations: int):
    """The placement, or the other way round refined from the initial `height` and no shift: the feet tell them
    apart where the scan shows them, the Chamfer cost elsewhere. (cost, placement, flip)."""
    with one_thread():  # as the other refinements, so that forked or not the placement is the same
        hypotheses = [(cost, at, flip),
                      search.refine(Placement(at.yaw + np.pi, height=height), flip, evaluations) + (flip,)]
    _, translation, _, rotation = search.placed(at, flip)
    vertices = search.posed(at.height, rotation, every_vertex=True)[1] + translation
    upright_frame = HALF_TURN_X if flip else np.eye(3)  # the toes are looked for with the feet down
    lateral = upright_frame @ rotation.apply([1.0, 0.0, 0.0])  # the body's left, feet down
    toes = toe_direction(points @ upright_frame, vertices @ upright_frame, lateral)
    if toes is None:
        return min(hypotheses, key=lambda h: h[0])
    toes = toes @ upright_frame
    return max(hypotheses, key=lambda h: float(search.rotation_of(h[1].yaw, h[2]).apply([0.0, 0.0, 1.0]) @ toes))


def _place_arms(search: PlacementSearch, best: GlobalFit, height, rotation, translation, reach_margin, reach_miss):
    """The rest pose with each arm raised or lowered: first as the trimmed Chamfer prefers, then where the scan
    reaches out farther than that arm (`held_out_arms`). (1, J, 3)."""
    body = search.body

    def placed_with(arms):
        _, vertices = search.posed(height, Rotation.from_rotvec(best.orientation), arms)
        search.evaluations += 1
        return trimmed_chamfer(search.scan_tree, search.scan, vertices + best.translation)

    arms = _arm_search(body, search.rest, best, placed_with, JOINT_INDEX)
    arm_index = {"left": np.flatnonzero(np.isin(body.part_labels, ARM_PARTS_L)),
                 "right": np.flatnonzero(np.isin(body.part_labels, ARM_PARTS_R))}
    sides = (("left", 1.0, JOINT_INDEX["left_shoulder"]), ("right", -1.0, JOINT_INDEX["right_shoulder"]))
    as_searched = search.posed(height, rotation, arms, every_vertex=True)[1] + translation
    search.evaluations += 1

    def arm_vertices(elevation):
        """Each side's arm vertices, with both shoulders at `elevation` (None: as the arm search left them)."""
        vertices = as_searched
        if elevation is not None:
            trial = arms.clone()
            for _, sign, joint in sides:
                trial[0, joint] = torch.as_tensor([0.0, 0.0, sign * elevation], dtype=trial.dtype)
            vertices = search.posed(height, rotation, trial, every_vertex=True)[1] + translation
            search.evaluations += 1
        return {side: vertices[index] for side, index in arm_index.items()}

    torso = as_searched[body.part_labels == PART_INDEX["torso"]]
    held_out_arms(arms[0], arm_vertices, search.scan, sides, rotation.apply([1.0, 0.0, 0.0]),
                  rotation.apply([0.0, 1.0, 0.0]), torso.mean(0), reach_margin, reach_miss)
    return arms
