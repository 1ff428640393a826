import pickle

import numpy as np
import pytest
import torch

from smplicit_fit.body import JOINT_INDEX, PART_INDEX, load_body_model, occlusion_map
from smplicit_fit.errors import InputError

from .smpl_fixture import synthetic_smpl_arrays

SHAPES = [
    {},
    {"gender": 1.0, "weight": 0.9, "height": 0.25, "age": 0.9},
    {"gender": 0.0, "muscle": 0.9, "height": 0.6, "weight": 0.2},
]


def plausible_pose(body, shape):
    """A non-trivial pose without self-contact: arms down, one knee and hip bent, head and trunk turned."""
    pose = body.pose_preset("rest", shape).clone()
    j = JOINT_INDEX
    pose[0, j["left_elbow"], 1] -= 0.5
    pose[0, j["right_knee"], 0] += 0.6
    pose[0, j["left_hip"], 0] -= 0.4
    pose[0, j["head"], 1] += 0.4
    pose[0, j["spine2"], 0] += 0.2
    pose[0, j["pelvis"], 1] += 0.7
    pose[0, j["right_shoulder"], 1] += 0.5
    return pose


def test_anny_forward_shapes(anny_body):
    shape = anny_body.default_shape(2)
    pose = anny_body.zero_pose(2)
    out = anny_body(shape, pose, torch.zeros(2, 3))
    n = anny_body.num_vertices
    assert out.vertices.shape == (2, n, 3)
    assert out.joints.shape == (2, 22, 3)
    assert out.transforms.shape == (2, n, 3, 4)
    assert out.vertices.dtype == torch.float32
    assert anny_body.faces.max() == n - 1
    assert anny_body.part_labels.shape == (n,)


def test_canonical_frame_faces_plus_z_left_is_plus_x(anny_body):
    shape = anny_body.default_shape()
    joints = anny_body.forward(shape, anny_body.zero_pose()).joints[0]
    j = JOINT_INDEX
    assert joints[j["head"], 1] > joints[j["pelvis"], 1] + 0.5  # y up
    assert joints[j["left_shoulder"], 0] > 0.1 and joints[j["right_shoulder"], 0] < -0.1
    assert joints[j["left_foot"], 2] > joints[j["left_ankle"], 2] + 0.05  # toes point forward (+z)
    height = float(np.ptp(anny_body.canonical(shape, "rest")[0, :, 1].numpy()))
    assert 1.6 < height < 1.85


@pytest.mark.parametrize("values", SHAPES)
def test_t_pose_arms_horizontal(anny_body, values):
    shape = anny_body.shape_from_dict(values)
    joints = anny_body.canonical_output(shape, "t_pose").joints[0]
    for side in ("left", "right"):
        shoulder = joints[JOINT_INDEX[f"{side}_shoulder"]]
        wrist = joints[JOINT_INDEX[f"{side}_wrist"]]
        assert abs(float(wrist[1] - shoulder[1])) < 0.03
        assert abs(float(wrist[0])) > abs(float(shoulder[0])) + 0.4  # straight out sideways


def test_a_star_opens_the_legs(anny_body):
    shape = anny_body.default_shape()
    gaps = {}
    for kind in ("t_pose", "a_star"):
        joints = anny_body.canonical_output(shape, kind).joints[0]
        gaps[kind] = float(joints[JOINT_INDEX["left_ankle"], 0] - joints[JOINT_INDEX["right_ankle"], 0])
    assert gaps["a_star"] > gaps["t_pose"] + 0.03


def test_rest_pose_reproduces_annys_own_pose(anny_body):
    """The T-pose re-parameterisation is exact: the rest preset gives Anny's identity-delta mesh."""
    shape = anny_body.shape_from_dict(SHAPES[1])
    ours = anny_body.canonical(shape, "rest")[0]
    native = anny_body.model(phenotype_kwargs=shape)["vertices"][0]
    c = anny_body.to_canonical
    assert torch.allclose(ours, native @ c.T, atol=1e-4)


def test_unpose_inverts_pose_near_the_body(anny_body):
    shape = anny_body.default_shape()
    pose = plausible_pose(anny_body, shape)
    transl = torch.tensor([[0.1, 0.9, -0.2]])
    canonical = anny_body.canonical(shape)
    rng = np.random.default_rng(0)
    pick = rng.integers(0, canonical.shape[1], 20000)
    points = canonical[:, pick] + torch.as_tensor(0.002 * rng.standard_normal((1, 20000, 3)), dtype=torch.float32)
    posed = anny_body.pose_points(points, shape, pose, transl)
    assert float((posed - points).norm(dim=-1).mean()) > 0.3  # the pose really moves things
    back = anny_body.unpose_points(posed, shape, pose, transl)
    error = (back - points).norm(dim=-1)
    # Nearest-vertex skinning folds space in thin slivers between neighbouring vertices; there the
    # inverse picks one of two preimages. Everywhere else it is exact.
    assert float((error < 1e-4).float().mean()) > 0.995
    again = anny_body.pose_points(back, shape, pose, transl)
    assert float(((again - posed).norm(dim=-1) < 1e-4).float().mean()) > 0.999


def test_gradients_reach_shape_and_pose(anny_body):
    shape = anny_body.default_shape().requires_grad_(True)
    pose = plausible_pose(anny_body, anny_body.default_shape()).requires_grad_(True)
    canonical = anny_body.canonical(anny_body.default_shape()).detach()
    points = anny_body.pose_points(canonical[:, ::50] + 0.01, shape.detach(), pose.detach()).detach()
    unposed = anny_body.unpose_points(points, shape, pose)
    unposed.square().sum().backward()
    assert shape.grad is not None and pose.grad is not None
    assert torch.isfinite(shape.grad).all() and torch.isfinite(pose.grad).all()
    assert float(shape.grad.abs().sum()) > 0 and float(pose.grad.abs().sum()) > 0


@pytest.mark.parametrize("spec", ["anny", "smpl"])
def test_posed_and_canonical_in_one_batch_equal_separate_calls(anny_body, tmp_path, spec):
    if spec == "smpl":
        np.savez(tmp_path / "model.npz", **synthetic_smpl_arrays())
        body = load_body_model(f"smpl:{tmp_path / 'model.npz'}")
    else:
        body = anny_body
    shape = body.default_shape().requires_grad_(True)
    pose = (plausible_pose(body, body.default_shape()) if spec == "anny"
            else body.zero_pose() + 0.1).requires_grad_(True)
    transl = torch.tensor([[0.1, 0.9, -0.2]])
    posed, canonical = body.posed_and_canonical(shape, pose, transl, ["t_pose", "a_star"])
    pairs = [(posed, body.forward(shape, pose, transl))]
    pairs += [(canonical[k], body.canonical_output(shape, k)) for k in canonical]
    for got, want in pairs:
        for a, b in zip(got, want):
            assert torch.allclose(a, b, rtol=0, atol=1e-6)
    (posed.vertices.sum() + canonical["a_star"].transforms.sum()).backward()
    assert float(shape.grad.abs().sum()) > 0 and float(pose.grad.abs().sum()) > 0


def test_a_constant_shape_is_posed_as_a_free_one(anny_body):
    """The kept rest model of a shape without gradient gives what a shape with one gives, and is not reused for
    another shape."""
    pose = plausible_pose(anny_body, anny_body.default_shape())
    shape = anny_body.default_shape()
    first = anny_body.forward(shape, pose).vertices
    again = anny_body.forward(shape.clone(), pose).vertices
    free = anny_body.forward(shape.clone().requires_grad_(True), pose).vertices
    assert torch.equal(first, again) and torch.equal(first, free.detach())
    other = shape.clone()
    other[0, 0] = 0.2
    assert float((anny_body.forward(other, pose).vertices - first).abs().max()) > 0.01


def test_body_parts_are_sided(anny_body):
    vertices = anny_body.canonical(anny_body.default_shape())[0].numpy()
    for name in ("upperarm", "lowerarm", "hand", "upperleg", "lowerleg", "foot"):
        left = vertices[anny_body.part_labels == PART_INDEX[f"{name}_l"]]
        right = vertices[anny_body.part_labels == PART_INDEX[f"{name}_r"]]
        assert len(left) > 50 and len(right) > 50
        assert np.median(left[:, 0]) > 0.05 and np.median(right[:, 0]) < -0.05


def test_pose_prior(anny_body):
    prior = anny_body.prior
    mean = prior.mean[None].clone()
    assert float(prior(mean)) == pytest.approx(0.0, abs=1e-6)
    bent = mean.clone()
    bent[0, JOINT_INDEX["left_knee"], 0] = -0.6  # knee bent the wrong way
    assert float(prior.limits(bent)) > 0.1
    ok = mean.clone()
    ok[0, JOINT_INDEX["left_knee"], 0] = 1.0  # a normal knee bend
    assert float(prior.limits(ok)) == 0.0
    assert float(prior.gaussian(bent)) > float(prior.gaussian(mean))
    free = mean.clone()
    free[0, JOINT_INDEX["pelvis"]] = torch.tensor([3.0, 1.0, 2.0])  # global orientation is not penalised
    assert float(prior(free)) == pytest.approx(0.0, abs=1e-6)


def test_occlusion_map(anny_body):
    torso = (anny_body.part_labels == PART_INDEX["torso"]).astype(np.float32)
    full = occlusion_map(anny_body.uv, anny_body.faces, np.ones(anny_body.num_vertices), size=64)
    part = occlusion_map(anny_body.uv, anny_body.faces, torso, size=64)
    assert full.shape == (64, 64) and full.dtype == np.float32
    covered = full > 0.5
    assert 0.2 < covered.mean() < 0.9  # the charts fill a good part of the layout
    assert np.all(part <= full + 1e-6)
    assert 0.05 < (part > 0.5).sum() / covered.sum() < 0.6


@pytest.mark.parametrize("suffix", [".npz", ".pkl"])
def test_synthetic_smpl_file_runs_through_the_interface(tmp_path, suffix):
    arrays = synthetic_smpl_arrays()
    path = tmp_path / f"model{suffix}"
    if suffix == ".npz":
        np.savez(path, **arrays)
    else:
        with open(path, "wb") as handle:
            pickle.dump(arrays, handle)
    body = load_body_model(f"smpl:{path}")
    assert body.shape_names[:2] == ("beta0", "beta1")
    shape = body.default_shape()
    out = body.forward(shape, body.zero_pose())
    assert torch.allclose(out.vertices[0], torch.as_tensor(arrays["v_template"], dtype=torch.float32), atol=1e-5)
    assert out.joints.shape == (1, 22, 3)
    pose = body.pose_preset("a_pose", shape)
    pose[0, JOINT_INDEX["left_elbow"], 1] = -0.7
    canonical = body.canonical(shape)
    points = canonical[:, ::3] + 0.003
    posed = body.pose_points(points, shape, pose)
    wrist = JOINT_INDEX["left_wrist"]
    assert float(body.forward(shape, pose).joints[0, wrist, 1]) < float(out.joints[0, wrist, 1]) - 0.2
    back = body.unpose_points(posed, shape, pose)
    assert float(((back - points).norm(dim=-1) < 1e-4).float().mean()) > 0.99
    assert set(np.unique(body.part_labels)) >= {PART_INDEX["torso"], PART_INDEX["head"]}


def test_bad_body_specs(tmp_path):
    with pytest.raises(InputError):
        load_body_model("mano")
    with pytest.raises(InputError):
        load_body_model(f"smpl:{tmp_path / 'missing.pkl'}")
    broken = tmp_path / "broken.npz"
    np.savez(broken, v_template=np.zeros((3, 3)))
    with pytest.raises(InputError) as info:
        load_body_model(f"smpl:{broken}")
    assert "\n" not in str(info.value)
