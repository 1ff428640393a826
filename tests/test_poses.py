import json
import math
from pathlib import Path

import numpy as np
import pytest
import roma
import torch
import trimesh
from scipy.spatial import cKDTree

from smplicit_fit.body import FITTING_JOINTS, JOINT_INDEX, PART_INDEX, PART_NAMES
from smplicit_fit.body.poses import (
    POSE_FORMAT,
    POSE_NAMES,
    SHIPPED_POSE_DIR,
    SHIPPED_POSES,
    load_pose,
    pose_from_record,
    pose_record,
    save_pose,
)
from smplicit_fit.errors import InputError

J = JOINT_INDEX
# Parts joined at a joint: where they meet, skinning folds skin into skin (armpit, groin, back of the knee);
# that is a crease, not a limb through the body. Any other pair of parts must stay apart.
ADJACENT_PARTS = {
    frozenset(pair)
    for side in "lr"
    for pair in (
        ("torso", f"upperarm_{side}"),
        (f"upperarm_{side}", f"lowerarm_{side}"),
        (f"lowerarm_{side}", f"hand_{side}"),
        ("torso", f"upperleg_{side}"),
        (f"upperleg_{side}", f"lowerleg_{side}"),
        (f"lowerleg_{side}", f"foot_{side}"),
    )
} | {frozenset(("torso", "neck")), frozenset(("neck", "head"))}


def record(joints, **keys):
    return {"format": POSE_FORMAT, "version": 1, "units": "degrees", **keys, "joints": joints}


def write(tmp_path, content, name="pose.json"):
    path = tmp_path / name
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return path


def posed(body, pose, shape=None):
    out = body.forward(body.default_shape() if shape is None else shape, pose)
    return out.vertices[0].double().numpy(), out.joints[0].double().numpy()


def _inside_body(body, vertices):
    """(V,) whether each vertex, moved 3 mm out along its normal, lies inside the body surface."""
    mesh = trimesh.Trimesh(vertices, body.faces, process=False)
    return mesh.contains(vertices + 0.003 * mesh.vertex_normals)


_INSIDE_AT_T_POSE = {}


def inside_at_t_pose(body, shape):
    """Vertices already 'inside' in the T-pose: folds of a part into itself (between the toes, the ears)."""
    key = tuple(shape[0].tolist())
    if key not in _INSIDE_AT_T_POSE:
        _INSIDE_AT_T_POSE[key] = _inside_body(body, posed(body, body.zero_pose(), shape)[0])
    return _INSIDE_AT_T_POSE[key]


def part_penetrations(body, shape, vertices):
    """{(part, part it is inside): vertex count} for parts that are not joined at a joint.

    A vertex that, moved 3 mm out along its normal, is inside the body (and was not in the T-pose) is inside
    another part: the one of its nearest vertex among the other parts."""
    labels = body.part_labels
    inside = _inside_body(body, vertices) & ~inside_at_t_pose(body, shape)
    found = {}
    for part in np.unique(labels[inside]):
        others = np.nonzero(labels != part)[0]
        _, nearest = cKDTree(vertices[others]).query(vertices[inside & (labels == part)])
        for other, count in zip(*np.unique(labels[others[nearest]], return_counts=True)):
            pair = (PART_NAMES[part], PART_NAMES[other])
            if frozenset(pair) not in ADJACENT_PARTS:
                found[pair] = int(count)
    return found


def clearance(body, vertices, parts, other_parts):
    """Smallest distance (metres) between the vertices of `parts` and those of `other_parts`."""
    mine = np.isin(body.part_labels, [PART_INDEX[p] for p in parts])
    theirs = np.isin(body.part_labels, [PART_INDEX[p] for p in other_parts])
    return float(cKDTree(vertices[theirs]).query(vertices[mine])[0].min())


def knee_bend_deg(joints, side):
    """Signed angle (degrees) from thigh to shin seen from the side (the y-z plane), > 0 bent as a knee bends.
    The rest legs of a body are a little bent already (Anny: 8.5 degrees): compare with the T-pose's."""
    hip, knee, ankle = (joints[J[f"{side}_{n}"], 1:] for n in ("hip", "knee", "ankle"))
    (ty, tz), (sy, sz) = knee - hip, ankle - knee
    return math.degrees(math.atan2(ty * sz - tz * sy, ty * sy + tz * sz))


# --- names, files, round trip ----------------------------------------------------------------------------------
@pytest.mark.parametrize("name", POSE_NAMES)
def test_every_name_loads(anny_body, name):
    pose = load_pose(name, anny_body, anny_body.default_shape())
    assert pose.shape == (1, 22, 3) and pose.dtype == anny_body.dtype
    assert torch.isfinite(pose).all()
    assert (pose.abs().max() > 0.1) == (name != "t-pose")


def test_presets_are_the_body_presets(anny_body):
    shape = anny_body.default_shape()
    assert torch.equal(load_pose("a-pose", anny_body, shape), anny_body.pose_preset("a_pose", shape))
    assert torch.equal(load_pose("T_Pose", anny_body, shape), anny_body.zero_pose())


def test_round_trip_file_tensor_file_tensor(anny_body, tmp_path):
    shape = anny_body.default_shape()
    pose = load_pose("walk", anny_body, shape) + 0.3 * torch.randn(1, 22, 3)  # like a fitted pose
    save_pose(tmp_path / "fitted.json", pose)
    again = load_pose(str(tmp_path / "fitted.json"), anny_body, shape)
    assert (again.double() - pose.double()).abs().max() < 1e-9
    save_pose(tmp_path / "again.json", again)
    assert json.loads((tmp_path / "again.json").read_text()) == pose_record(pose)
    assert (load_pose(str(tmp_path / "again.json"), anny_body, shape).double() - pose.double()).abs().max() < 1e-9


def test_units_euler_and_base(anny_body, tmp_path):
    shape = anny_body.default_shape()
    radians = load_pose(str(write(tmp_path, record({"left_knee": [math.pi / 3, 0, 0]}, units="radians"))),
                        anny_body, shape)
    degrees = pose_from_record(record({"left_knee": [60, 0, 0]}), anny_body, shape)
    assert torch.allclose(radians, degrees, atol=1e-7)
    assert radians[0, J["left_knee"], 0] == pytest.approx(math.pi / 3) and radians.abs().sum() == radians.abs().max()

    # euler-XYZ [a, 0, c]: R = Rx(a) Rz(c), the z turn first (lowers an arm), then x about the parent's axes
    euler = pose_from_record(record({"left_shoulder": [20, 0, -75]}, rotation="euler-XYZ"), anny_body, shape)
    expected = roma.rotvec_to_rotmat(torch.tensor([math.radians(20), 0, 0])) @ roma.rotvec_to_rotmat(
        torch.tensor([0, 0, math.radians(-75)]))
    assert torch.allclose(roma.rotvec_to_rotmat(euler[0, J["left_shoulder"]]), expected, atol=1e-6)

    based = pose_from_record(record({"left_elbow": [0, -30, 0]}, base="a-pose"), anny_body, shape)
    a_pose = anny_body.pose_preset("a_pose", shape)
    assert based[0, J["left_elbow"], 1] == pytest.approx(math.radians(-30))
    others = [j for j in range(22) if j != J["left_elbow"]]
    assert torch.equal(based[0, others], a_pose[0, others])


def test_shipped_files_are_plain_pose_files():
    for name in SHIPPED_POSES:
        content = json.loads((SHIPPED_POSE_DIR / f"{name}.json").read_text())
        assert content["format"] == POSE_FORMAT and content["version"] == 1 and content["description"]
        assert set(content["joints"]) <= set(FITTING_JOINTS)


# --- errors: one line each, naming the problem -----------------------------------------------------------------
BAD_FILES = {
    "not JSON": ('{"format": "smplicit-fit pose",', "is not JSON"),
    "binary": (b"\xff\xfe\x00", "is not JSON"),
    "a list": ("[1, 2, 3]", "expected a JSON object"),
    "wrong format tag": (dict(record({}), format="smpl pose"), 'is not a pose file: "format" is "smpl pose"'),
    "no format tag": ({"joints": {}}, '"format" is null'),
    "version": (dict(record({}), version=2), "version 2 is not one"),
    "version true": (dict(record({}), version=True), "version true is not one"),
    "units": (dict(record({}), units="deg"), '"units" must be "radians" or "degrees", got "deg"'),
    "no units": ({"format": POSE_FORMAT, "version": 1, "joints": {}}, '"units" must be'),
    "unknown key": (dict(record({}), joint={}), "unknown key(s) 'joint'"),
    "unknown joint": (record({"left_elbw": [0, 0, 0]}), "unknown joint 'left_elbw'; joints are pelvis, left_hip"),
    "short vector": (record({"left_elbow": [0, 1]}), "joint 'left_elbow' needs 3 numbers [x, y, z], got [0, 1]"),
    "long vector": (record({"left_elbow": [0, 1, 2, 3]}), "needs 3 numbers"),
    "a string": (record({"left_elbow": ["0", 1, 2]}), "needs 3 numbers"),
    "a number": (record({"left_elbow": 1.0}), "needs 3 numbers"),
    "NaN": ('{"format": "smplicit-fit pose", "version": 1, "units": "degrees", "joints": {"neck": [NaN, 0, 0]}}',
            "joint 'neck' has a non-finite value"),
    "infinity": ('{"format": "smplicit-fit pose", "version": 1, "units": "radians", "joints": {"neck": [0, 1e999, 0]}}',
                 "joint 'neck' has a non-finite value"),
    "joints not an object": (dict(record({}), joints=[1, 2, 3]), '"joints" must be an object'),
    "rotation": (dict(record({}), rotation="quaternion"), '"rotation" must be "axis-angle" or "euler-"'),
    "euler sequence": (dict(record({}), rotation="euler-XY"), 'got "euler-XY"'),
    "euler mixed case": (dict(record({}), rotation="euler-Xyz"), 'got "euler-Xyz"'),
    "base": (dict(record({}), base="jump"), 'unknown base pose "jump"; bases are a-pose, t-pose, walk, sit'),
}


@pytest.mark.parametrize("case", BAD_FILES)
def test_bad_pose_file_is_one_line_input_error(anny_body, tmp_path, case):
    content, expected = BAD_FILES[case]
    path = tmp_path / "bad.json"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        write(tmp_path, content, "bad.json")
    with pytest.raises(InputError) as error:
        load_pose(str(path), anny_body, anny_body.default_shape())
    message = str(error.value)
    assert "\n" not in message and str(path) in message
    assert expected in message, message


@pytest.mark.parametrize("spec, expected", [
    ("jump", "unknown pose 'jump'; use one of a-pose, t-pose, walk, sit"),
    ("missing.json", "pose file missing.json not found; use one of a-pose"),
    ("poses/walk.json", "pose file poses/walk.json not found"),
])
def test_unknown_name_or_missing_file(anny_body, spec, expected):
    with pytest.raises(InputError) as error:
        load_pose(spec, anny_body, anny_body.default_shape())
    assert "\n" not in str(error.value) and expected in str(error.value), str(error.value)


def test_pose_record_checks_its_tensor():
    with pytest.raises(ValueError, match=r"shape \(1, 22, 3\)"):
        pose_record(torch.zeros(22, 3))
    with pytest.raises(ValueError, match="non-finite"):
        pose_record(torch.full((1, 22, 3), float("nan")))


# --- what the shipped poses look like --------------------------------------------------------------------------
def test_walk_is_mid_stride_with_arms_down_and_swinging(anny_body):
    vertices, joints = posed(anny_body, load_pose("walk", anny_body, anny_body.default_shape()))
    _, standing = posed(anny_body, anny_body.zero_pose())
    stride = joints[J["left_ankle"], 2] - joints[J["right_ankle"], 2]
    assert abs(stride) > 0.4  # one foot forward of the other (the pose has ~0.68 m)
    swing = joints[J["left_wrist"], 2] - joints[J["right_wrist"], 2]
    assert swing * stride < 0 and abs(swing) > 0.2  # arms opposite the legs
    for side in ("left", "right"):
        assert 5 < knee_bend_deg(joints, side) - knee_bend_deg(standing, side) < 45  # knees a little bent
        # arms down by the sides, not a T: the wrist well below the shoulder
        assert joints[J[f"{side}_wrist"], 1] < joints[J[f"{side}_shoulder"], 1] - 0.35


def test_sit_has_level_thighs_upright_shins_and_low_hips(anny_body):
    shape = anny_body.default_shape()
    standing_vertices, standing = posed(anny_body, anny_body.zero_pose())
    vertices, joints = posed(anny_body, load_pose("sit", anny_body, shape))
    for side in ("left", "right"):
        hip, knee, ankle = (joints[J[f"{side}_{n}"]] for n in ("hip", "knee", "ankle"))
        thigh = np.linalg.norm(standing[J[f"{side}_knee"]] - standing[J[f"{side}_hip"]])
        assert knee[2] - hip[2] > 0.9 * thigh  # knees in front of the hips by about a thigh length
        assert abs(knee[1] - hip[1]) < 0.15 * thigh  # thighs about level: hips at ~90 degrees
        assert 80 < knee_bend_deg(joints, side) - knee_bend_deg(standing, side) < 100  # knees at ~90 degrees
        assert joints[J[f"{side}_wrist"], 1] < joints[J[f"{side}_shoulder"], 1] - 0.2
    # the hips as high above the feet as a chair seat, not as standing
    seat = joints[J["left_hip"], 1] - vertices[:, 1].min()
    assert seat < 0.6 * (standing[J["left_hip"], 1] - standing_vertices[:, 1].min())


HEAVY = {"weight": 1.0, "muscle": 1.0}  # the widest body: arms and hands closest to the torso and thighs


@pytest.mark.parametrize("name, shape_values", [(name, {}) for name in (*SHIPPED_POSES, "a-pose")]
                         + [("walk", HEAVY), ("sit", HEAVY)], ids=[*SHIPPED_POSES, "a-pose", "walk-heavy", "sit-heavy"])
def test_no_part_passes_through_another(anny_body, name, shape_values):
    shape = anny_body.shape_from_dict(shape_values)
    vertices, _ = posed(anny_body, load_pose(name, anny_body, shape), shape)
    assert part_penetrations(anny_body, shape, vertices) == {}
    arms = [f"{p}_{s}" for p in ("lowerarm", "hand") for s in "lr"]
    assert clearance(anny_body, vertices, arms, ["torso"]) > 0.02
    assert clearance(anny_body, vertices, ["upperleg_l", "lowerleg_l", "foot_l"],
                     ["upperleg_r", "lowerleg_r", "foot_r"]) > 0.02
    assert clearance(anny_body, vertices, ["hand_l", "hand_r"], [f"upperleg_{s}" for s in "lr"]) > 0.01


@pytest.mark.parametrize("joints, pair", [
    ({"left_hip": [0, 0, -20]}, ("upperleg_l", "upperleg_r")),  # thighs crossed into each other
    ({"left_shoulder": [0, -70, -75], "left_elbow": [0, -90, 0]}, ("lowerarm_l", "torso")),  # forearm in belly
    ({"left_shoulder": [0, 0, -100], "right_shoulder": [0, 0, 100]}, ("hand_l", "upperleg_l")),  # arms in hips
], ids=["thighs-crossed", "forearm-in-belly", "arms-in-hips"])
def test_penetration_check_sees_limbs_through_the_body(anny_body, joints, pair):
    shape = anny_body.default_shape()
    vertices, _ = posed(anny_body, pose_from_record(record(joints, rotation="euler-XYZ"), anny_body, shape))
    assert part_penetrations(anny_body, shape, vertices).get(pair, 0) > 5


def test_the_documented_example_reads(anny_body):
    text = (Path(__file__).parents[1] / "docs" / "poses.md").read_text()
    example = json.loads(text.split("```json")[1].split("```")[0])
    pose = pose_from_record(example, anny_body, anny_body.default_shape())
    assert pose[0, J["head"], 1] == pytest.approx(math.radians(30))
    assert pose[0, J["left_shoulder"], 2] == pytest.approx(math.radians(-75))
