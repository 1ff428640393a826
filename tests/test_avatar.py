"""avatar.glb as a rigged character: the body models' rigs, the garments' skins, and the file read back as a
glTF consumer reads it (node transforms, inverse bind matrices, four influences a vertex)."""
import numpy as np
import pygltflib
import pytest
import torch
from scipy.spatial.transform import Rotation

from smplicit_fit import render
from smplicit_fit.avatar import gltf, rigging
from smplicit_fit.avatar.files import CLIP, outfit_avatar
from smplicit_fit.body import JOINT_INDEX, load_body_model, skinning
from smplicit_fit.geometry.transforms import apply_transform

from .outfit_fixture import make_outfit
from .smpl_fixture import synthetic_smpl_arrays


@pytest.fixture(scope="module")
def outfit(anny_body):
    return make_outfit(anny_body, {"upper": "longsleeve", "pants": "trousers"})


@pytest.fixture(scope="module")
def glb(outfit, anny_body):
    return gltf.avatar_glb(outfit_avatar(outfit, anny_body))


def _lbs(rig, weights, vertices, pose):
    return rigging.skin(rig, weights, vertices, pose)


def test_anny_rig_skins_its_vertices_as_the_model_does(anny_body):
    shape = anny_body.default_shape()
    shape[0, anny_body.shape_names.index("weight")] = 0.8
    pose = anny_body.pose_preset("a_pose", shape)
    pose[0, JOINT_INDEX["left_elbow"], 1] = 0.9
    pose[0, JOINT_INDEX["right_hip"], 0] = -0.5
    translation = torch.tensor([[0.1, 0.9, -0.2]])
    rig = anny_body.rig(shape, pose, translation)
    expected = anny_body.forward(shape, pose, translation).vertices[0].double().numpy()
    assert np.abs(_lbs(rig, rig.weights, rig.bind_vertices, 0) - expected).max() < 1e-5
    assert len(rig.bone_names) == len(rig.parents) == rig.world.shape[1]
    assert all(p < i for i, p in enumerate(rig.parents))  # parent-first, one root
    assert rig.parents.count(-1) == 1 and "lowerarm01.L" in rig.bone_names
    rotations = rig.world[0, :, :3, :3]
    assert np.abs(rotations @ np.swapaxes(rotations, 1, 2) - np.eye(3)).max() < 1e-5  # rigid bones


def test_smpl_rig_makes_its_first_pose_exactly(tmp_path):
    np.savez(tmp_path / "model.npz", **synthetic_smpl_arrays())
    body = load_body_model(f"smpl:{tmp_path / 'model.npz'}")
    generator = torch.Generator().manual_seed(1)
    shape = 0.5 * torch.randn(1, 10, generator=generator)
    poses = 0.3 * torch.randn(2, 22, 3, generator=generator)
    rig = body.rig(shape, poses, torch.tensor([[0.1, 0.2, 0.3]]))
    expected = body.forward(shape, poses[:1], torch.tensor([[0.1, 0.2, 0.3]])).vertices[0].double().numpy()
    assert np.abs(_lbs(rig, rig.weights, rig.bind_vertices, 0) - expected).max() < 1e-5
    assert rig.bone_names[:3] == ["pelvis", "left_hip", "right_hip"]


def test_strongest_keeps_four_influences_summing_to_one():
    weights = np.random.default_rng(0).dirichlet(np.ones(9), size=50)
    kept = rigging.strongest(weights)
    assert np.all((kept > 0).sum(1) == rigging.INFLUENCES)
    assert np.allclose(kept.sum(1), 1.0)
    top = np.argsort(-weights, 1)[:, :4]
    assert np.all(np.take_along_axis(kept, top, 1) > 0)


def test_strongest_keeps_bone_zero_in_a_row_of_fewer_weights_than_slots():
    """SMPL's pelvis is bone 0, where a row's empty slots point too: its weight must survive them."""
    weights = np.array([[0.6, 0.0, 0.4, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0, 0.0]])
    assert np.allclose(rigging.strongest(weights), weights)


def test_influences_are_the_largest_weights_in_order_ties_to_the_lower_bone():
    """The sparse sort gives what a stable sort of every weight gives, ties and rows of few weights included."""
    rng = np.random.default_rng(1)
    for weights in (rng.integers(0, 4, (200, 12)) * (rng.random((200, 12)) < 0.4) / 3.0,  # ties, empty rows
                    rng.dirichlet(np.ones(9), 50) * (rng.random((50, 9)) < 0.6), np.zeros((3, 2)),
                    -rng.random((4, 6))):  # the general path
        for count in (1, rigging.INFLUENCES, 11):
            joints, kept = rigging.influences(weights, count)
            order = np.argsort(-weights, axis=1, kind="stable")[:, :count]
            expected = np.take_along_axis(weights, order, axis=1)
            assert joints.shape == kept.shape == expected.shape and joints.dtype == np.intp
            assert np.array_equal(kept, expected)
            assert np.array_equal(joints, np.where(expected == 0.0, 0, order))


def test_garment_weights_blend_where_the_nearest_bones_change(anny_body):
    """A strip of cloth across from the left thigh to the right one: nearest-vertex weights jump in the middle;
    blended, no edge changes more than half its weight, while the ends keep their own leg's weights."""
    with torch.no_grad():
        body = anny_body.canonical(anny_body.default_shape(), "a_star")[0].double().numpy()
    weights = anny_body.weights.double().numpy()
    knee_height = body[:, 1].min() + 0.35 * np.ptp(body[:, 1])
    x = np.linspace(-0.15, 0.15, 61)
    strip = np.stack([np.stack([x, np.full_like(x, knee_height + dy), np.full_like(x, 0.12)], 1)
                      for dy in (0.0, 0.01)]).reshape(-1, 3)
    n = len(x)
    faces = np.array([[i, i + 1, n + i] for i in range(n - 1)] + [[i + 1, n + i + 1, n + i] for i in range(n - 1)])
    blended = skinning.surface_weights(body, weights, strip, faces)
    raw = weights[np.argmin(np.linalg.norm(strip[:, None] - body[None], axis=2), axis=1)]
    jump = lambda w: np.abs(w[faces[:, 0]] - w[faces[:, 1]]).sum(1).max()  # noqa: E731
    assert jump(raw) > 1.0 and jump(blended) < 0.5
    assert np.allclose(blended.sum(1), 1.0)
    assert np.abs(blended[0] - raw[0]).sum() < 1e-6  # 15 cm from the seam: its own leg alone


def _read_glb(data: bytes):
    """Per mesh node name: (vertices as a glTF viewer skins them in the file's opening pose, faces), and the doc."""
    doc = pygltflib.GLTF2.load_from_bytes(data)
    blob = doc.binary_blob()

    def array(index):
        accessor = doc.accessors[index]
        view = doc.bufferViews[accessor.bufferView]
        dtype = {pygltflib.FLOAT: np.float32, pygltflib.UNSIGNED_INT: np.uint32,
                 pygltflib.UNSIGNED_SHORT: np.uint16, pygltflib.UNSIGNED_BYTE: np.uint8}[accessor.componentType]
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[accessor.type]
        flat = np.frombuffer(blob, dtype, accessor.count * width, view.byteOffset + (accessor.byteOffset or 0))
        return flat.reshape(accessor.count, width)

    world = {}

    def walk(index, parent):
        node = doc.nodes[index]
        local = np.eye(4)
        local[:3, :3] = Rotation.from_quat(node.rotation or [0, 0, 0, 1]).as_matrix()
        local[:3, 3] = node.translation or [0, 0, 0]
        world[index] = parent @ local
        for child in node.children:
            walk(child, world[index])

    for index in doc.scenes[0].nodes:
        walk(index, np.eye(4))
    skin = doc.skins[0]
    inverse_bind = np.transpose(array(skin.inverseBindMatrices).reshape(-1, 4, 4), (0, 2, 1)).astype(np.float64)
    joint_maps = np.stack([world[j] for j in skin.joints]) @ inverse_bind
    meshes = {}
    for index in doc.scenes[0].nodes:
        node = doc.nodes[index]
        if node.mesh is None:
            continue
        primitive = doc.meshes[node.mesh].primitives[0]
        positions = array(primitive.attributes.POSITION).astype(np.float64)
        joints = array(primitive.attributes.JOINTS_0).astype(int)
        weights = array(primitive.attributes.WEIGHTS_0).astype(np.float64)
        maps = np.einsum("vk,vkij->vij", weights, joint_maps[joints])
        skinned = (maps[:, :3, :3] @ positions[..., None])[..., 0] + maps[:, :3, 3]
        meshes[node.name] = (skinned, array(primitive.indices).reshape(-1, 3), weights)
    return meshes, doc


def test_avatar_opens_in_the_fitted_pose_as_fitted(outfit, glb):
    meshes, doc = _read_glb(glb)
    to_canonical = np.linalg.inv(outfit.to_scan)
    expected = {"body": apply_transform(to_canonical, outfit.body_vertices),
                **{g.cls: apply_transform(to_canonical, g.vertices) for g in outfit.garments}}
    assert set(meshes) == set(expected) == {"body", "upper", "pants"}
    for name, (skinned, faces, weights) in meshes.items():
        assert np.abs(skinned - expected[name]).max() < 1e-4, name  # 0.1 mm, float32 storage
        assert np.abs(weights.sum(1) - 1).max() < 1e-5
    assert doc.skins[0].joints and len(doc.skins[0].joints) == len(load_body_model("anny").bone_labels)
    names = [n.name for n in doc.nodes]
    assert "lowerarm01.L" in names and "lowerarm01.R" in names and "avatar" in names
    assert [m.name for m in doc.materials] == ["body", "upper", "pants"]
    assert all(doc.meshes[n.mesh].primitives[0].attributes.NORMAL is not None for n in doc.nodes if n.mesh is not None)


def test_avatar_clip_runs_through_its_poses(glb):
    _, doc = _read_glb(glb)
    (clip,) = doc.animations
    assert clip.name == "pose"
    times = doc.accessors[clip.samplers[0].input]
    assert times.count == 2 * len(CLIP) + 1 and times.max == [float(len(CLIP))]  # each pose held, then back
    animated = {doc.nodes[c.target.node].name for c in clip.channels if c.target.path == "rotation"}
    assert {"lowerarm01.L", "upperleg01.R", "root"} <= animated


def test_avatar_is_in_metres_y_up_whatever_the_scan(anny_body, glb):
    """The same outfit as a z-up millimetre scan would hold it gives the same avatar."""
    to_scan = np.eye(4)
    to_scan[:3, :3] = 1000.0 * Rotation.from_euler("x", 90, degrees=True).as_matrix()
    to_scan[:3, 3] = (5.0, -20.0, 300.0)
    other = gltf.avatar_glb(outfit_avatar(make_outfit(anny_body, {"upper": "longsleeve", "pants": "trousers"},
                                                      to_scan=to_scan), anny_body))
    ours, theirs = _read_glb(glb)[0], _read_glb(other)[0]
    for name in ours:
        assert np.abs(ours[name][0] - theirs[name][0]).max() < 1e-4
    height = np.ptp(ours["body"][0], axis=0)
    assert 1.4 < height[1] < 2.0 and height[1] > 3 * height[2]  # standing along +y, metres


def test_bending_the_left_elbow_moves_the_left_sleeve_alone(outfit, anny_body):
    """The garments' skins follow their limbs: with the left forearm bent, the upper's vertices beyond the
    left elbow move, those on the right arm do not."""
    shape = torch.as_tensor([outfit.shape])
    bent = torch.as_tensor([outfit.pose]).clone()
    bent[0, JOINT_INDEX["left_elbow"], 1] += 1.2
    avatar = rigging.build_avatar(outfit, anny_body, {"fitted": torch.as_tensor([outfit.pose]), "bent": bent},
                                  render.PALETTE)
    upper = next(m for m in avatar.meshes if m.name == "upper")
    before, after = _lbs(avatar.rig, upper.weights, upper.vertices, 0), _lbs(avatar.rig, upper.weights,
                                                                              upper.vertices, 1)
    moved = np.linalg.norm(after - before, axis=1)
    with torch.no_grad():
        joints = anny_body.forward(shape, torch.as_tensor([outfit.pose]),
                                   torch.as_tensor([outfit.translation])).joints[0].numpy()
    elbow_x = joints[JOINT_INDEX["left_elbow"], 0]
    shoulder_x = joints[JOINT_INDEX["right_shoulder"], 0]
    assert np.all(moved[before[:, 0] < shoulder_x] < 1e-6)  # the right arm's side stays
    beyond = before[:, 0] > elbow_x + 0.03
    assert beyond.sum() > 100  # a long sleeve: it bends with the forearm
    assert np.median(moved[beyond]) > 0.02
