"""Global placement on the shipped example scan: which way the person faces, and what they stand on."""
import dataclasses
import os

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from smplicit_fit.body import JOINT_INDEX
from smplicit_fit.fitting.global_init import global_fit, held_out_arms
from smplicit_fit.fitting.inputs import without_support
from smplicit_fit.fitting.support import SLICE, _area, support_top
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.scans import read_scan

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "scan.ply")


@pytest.fixture(scope="module")
def example():
    return read_scan(EXAMPLE)


def _slab(points: np.ndarray, height: float, rng, half: float = 0.4) -> np.ndarray:
    """Surface points of a (2 half) x (2 half) m block of `height` under the scan's feet, its top where the
    soles are."""
    floor = points[:, 1].min()
    centre = np.median(points[:, [0, 2]], axis=0)
    top = rng.uniform(-half, half, (4000, 2)) + centre
    sides = rng.uniform(-half, half, (3000, 2)) + centre
    side = rng.integers(0, 4, 3000)
    sides[side == 0, 0], sides[side == 1, 0] = centre[0] - half, centre[0] + half
    sides[side == 2, 1], sides[side == 3, 1] = centre[1] - half, centre[1] + half
    return np.concatenate([
        np.column_stack([top[:, 0], np.full(4000, floor), top[:, 1]]),
        np.column_stack([sides[:, 0], floor - rng.uniform(0, height, 3000), sides[:, 1]]),
    ])


def test_a_person_alone_stands_on_no_support(example):
    assert support_top(example.points) is None


@pytest.mark.parametrize("height", [0.06, 0.15, 0.3])
def test_a_pedestal_is_found_at_its_top(example, height):
    rng = np.random.default_rng(3)
    floor = example.points[:, 1].min()
    points = np.concatenate([example.points, _slab(example.points, height, rng)])
    top = support_top(points)
    assert top is not None and -0.001 <= top - floor <= 0.011  # the cut above it keeps the soles


def test_a_pedestal_a_little_wider_than_the_legs_is_found(example):
    """A plinth 5 times the area of the narrowest leg cross-section just above it (feet set wide on a
    small block, as wardrobe scans and booth floors give): still a support."""
    rng = np.random.default_rng(5)
    floor = example.points[:, 1].min()
    narrowest = min(_area(example.points, floor + k * SLICE, floor + (k + 1) * SLICE) for k in range(4))
    half = 0.5 * np.sqrt(5.0 * narrowest)
    points = np.concatenate([example.points, _slab(example.points, 0.2, rng, half)])
    top = support_top(points)
    assert top is not None and -0.001 <= top - floor <= 0.011


def test_pedestal_points_are_left_out_and_reported(example):
    rng = np.random.default_rng(4)
    slab = _slab(example.points, 0.15, rng)
    points = np.concatenate([example.points, slab])
    labels = np.concatenate([example.labels, np.zeros(len(slab), np.uint8)])
    scan = dataclasses.replace(example, points=points, normals=None, faces=None, labels=labels, colors=None)
    target = ScanTarget.from_scan(scan, len(points), 0)
    notes = []
    kept, support = without_support(scan, target, notes)
    assert support[len(example.points):].mean() > 0.95  # the slab's vertices
    assert support[: len(example.points)].mean() < 0.01  # hardly any of the person's
    assert len(kept.points) < len(points) - 0.95 * len(slab)
    assert len(notes) == 1 and "support" in notes[0]


@pytest.mark.parametrize("yaw,upside_down", [(0.0, False), (np.pi, False), (0.5 * np.pi, True), (2.66, True)])
def test_placement_faces_the_way_the_toes_point(anny_body, example, yaw, upside_down):
    """Front and back give nearly the same silhouette; the placement must still face the way the scan does,
    also when the file has the person upside down."""
    turn = Rotation.from_rotvec([0.0, yaw, 0.0]) * (
        Rotation.from_rotvec([np.pi, 0.0, 0.0]) if upside_down else Rotation.identity())
    points = turn.apply(example.points)
    fit = global_fit(anny_body, points, starts=12, evaluations=40)
    facing = Rotation.from_rotvec(fit.orientation).apply([0.0, 0.0, 1.0])
    expected = turn.apply([0.0, 0.0, 1.0])
    assert fit.flipped == upside_down
    assert facing @ expected > np.cos(np.radians(35))
    # Soles on the scan's floor: the body is neither shrunk nor floated into the middle of the scan.
    pose = torch.as_tensor(fit.pose)[None].clone()
    pose[0, 0] = torch.as_tensor(fit.orientation)
    with torch.no_grad():
        vertices = anny_body.forward(torch.as_tensor(fit.shape)[None], pose).vertices[0].numpy() + fit.translation
    soles = (vertices[:, 1].max() - points[:, 1].max()) if upside_down else (vertices[:, 1].min() - points[:, 1].min())
    assert abs(soles) < 0.05
    assert abs(np.ptp(vertices[:, 1]) - np.ptp(points[:, 1])) < 0.12


def test_an_arm_held_out_to_the_side_is_raised_to_the_scans_hand(anny_body):
    """One arm at 0.6 rad below the horizontal, the other at rest: the trimmed Chamfer alone leaves the held-out
    arm at rest, 0.25 rad too low (it trims about an arm's share of points); the scan's reach must raise it."""
    pose = anny_body.pose_preset("rest", anny_body.default_shape()).clone()
    left, right = JOINT_INDEX["left_shoulder"], JOINT_INDEX["right_shoulder"]
    pose[0, right] = torch.tensor([0.0, 0.0, 0.6])  # right side: elevation -0.6
    with torch.no_grad():
        vertices = anny_body.forward(anny_body.default_shape(), pose).vertices[0].numpy()
    points = Rotation.from_rotvec([0.0, 1.0, 0.0]).apply(vertices[::3])
    fit = global_fit(anny_body, points, starts=12, evaluations=40)
    assert abs(fit.pose[right, 2] - 0.6) < 0.12
    assert abs(fit.pose[left, 2] - pose[0, left, 2].item()) < 0.1


def _stick_arms(elevation_of):
    """Arm vertices of a stick figure: from shoulders 0.2 m out at height 0.5 m, 0.6 m long, at each side's
    elevation."""
    along = np.linspace(0.0, 0.6, 30)
    arms = {}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        e = elevation_of(side)
        arms[side] = np.column_stack([sign * (0.2 + along * np.cos(e)), 0.5 + along * np.sin(e), np.zeros(30)])
    return arms


@pytest.mark.parametrize("extreme, expected", [
    ((-0.2 - 0.6 * np.cos(0.3), 0.5 - 0.6 * np.sin(0.3)), ["right"]),  # a hand held out: that arm goes to it
    ((-1.4, 0.5), []),  # farther than any hand reaches (a pole beside the person): no arm moves
])
def test_held_out_arms_follow_the_scans_farthest_points_only_where_a_hand_can_be(extreme, expected):
    rng = np.random.default_rng(0)
    torso = rng.uniform([-0.2, -0.4, -0.1], [0.2, 0.6, 0.1], (3000, 3))
    resting = _stick_arms(lambda side: -0.85)["left"][::2]  # the left arm hangs as at rest
    hand = np.array([extreme[0], extreme[1], 0.0]) + rng.normal(0, 0.01, (40, 3))
    scan = np.concatenate([torso, resting, hand])
    pose = torch.zeros(22, 3)
    pose[JOINT_INDEX["left_shoulder"], 2], pose[JOINT_INDEX["right_shoulder"], 2] = -0.85, 0.85
    sides = (("left", 1.0, JOINT_INDEX["left_shoulder"]), ("right", -1.0, JOINT_INDEX["right_shoulder"]))

    def arm_vertices(elevation):
        return _stick_arms(lambda side: -0.85 if elevation is None else elevation)

    before = pose.clone()
    changed = held_out_arms(pose, arm_vertices, scan, sides, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]),
                            np.zeros(3))
    assert changed == expected
    right = JOINT_INDEX["right_shoulder"]
    unchanged = [j for j in range(22) if j != right or not expected]
    assert torch.equal(pose[unchanged], before[unchanged])
    if expected:
        assert abs(-pose[right, 2].item() - (-0.3)) < 0.06  # the right arm's elevation, its pose sign mirrored
