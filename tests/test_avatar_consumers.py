"""avatar.glb through its real consumers: the Khronos glTF validator and Blender's glTF importer
(smplicit_fit/avatar/consumers.py). scripts/ensure-test-tools.sh installs both; where one is missing its tests
skip with the reason.

A toy rigged GLB (two boxes on a three-bone arm, built here with pygltflib) checks the checks; the avatar the
exporter writes for a fitted outfit is checked the same way, and posing its left elbow must move the left
sleeve with the forearm and nothing on the right.
"""
import os

import numpy as np
import pygltflib
import pytest
import trimesh

from smplicit_fit.avatar import consumers

needs_validator = pytest.mark.skipif(consumers.validator_available() is not None,
                                     reason=str(consumers.validator_available()))
needs_blender = pytest.mark.skipif(consumers.blender_available() is not None,
                                   reason=str(consumers.blender_available()))

MOVED_M = 0.01  # blender_check.py's threshold: a vertex moved when it went further than 1 cm

# ---------------------------------------------------------------------------------------------------------------
# The toy avatar: glTF frame (metres, +Y up, facing +Z); the arm points along +x (the body's left) at y = 1.4.
TOY_BONES = ("root", "upperarm01.L", "lowerarm01.L")
TOY_PARENTS = (-1, 0, 1)
TOY_OFFSETS = ((0.0, 1.0, 0.0), (0.1, 0.4, 0.0), (0.25, 0.0, 0.0))  # each bone's translation from its parent
TOY_ELBOW_X = 0.35
# The sleeve's rings along x and, per ring, (joint, weight) pairs: the shoulder ring shared with the root, the
# elbow ring shared between the upper and lower arm, the forearm's rings on the lower arm alone.
SLEEVE_RINGS = (0.12, 0.2, 0.3, 0.4, 0.5, 0.6)
SLEEVE_WEIGHTS = (((0, 0.5), (1, 0.5)), ((1, 1.0),), ((1, 1.0),), ((1, 0.25), (2, 0.75)), ((2, 1.0),), ((2, 1.0),))

FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT = 5126, 5121, 5123


def _sleeve_tube(rings, half_size=0.05, y=1.4):
    """A square tube along x: (4 * len(rings), 3) vertices, ring by ring, and its closed triangle faces."""
    corners = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], dtype=float) * half_size
    vertices = np.array([(x, y + cy, cz) for x in rings for cy, cz in corners])
    faces = []
    for r in range(len(rings) - 1):
        for c in range(4):
            a, b = 4 * r + c, 4 * r + (c + 1) % 4
            faces += [(a, a + 4, b), (b, a + 4, b + 4)]
    last = 4 * (len(rings) - 1)
    faces += [(0, 2, 1), (0, 3, 2), (last, last + 1, last + 2), (last, last + 2, last + 3)]
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    trimesh.repair.fix_normals(mesh)
    return mesh


class _Blob:
    """The GLB's one binary buffer: accessors appended, each 4-byte aligned in its own buffer view."""

    def __init__(self, gltf):
        self.gltf, self.data = gltf, bytearray()

    def add(self, array, component, kind, target=None, bounds=False):
        array = np.ascontiguousarray(array)
        self.data += b"\0" * (-len(self.data) % 4)
        view = pygltflib.BufferView(buffer=0, byteOffset=len(self.data), byteLength=array.nbytes, target=target)
        self.data += array.tobytes()
        self.gltf.bufferViews.append(view)
        flat = array.reshape(len(array), -1)
        accessor = pygltflib.Accessor(bufferView=len(self.gltf.bufferViews) - 1, componentType=component,
                                      count=len(array), type=kind,
                                      min=flat.min(0).tolist() if bounds else None,
                                      max=flat.max(0).tolist() if bounds else None)
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1


def _accessor(gltf, index) -> np.ndarray:
    """An accessor's values (count, components) from a GLB's binary buffer (tightly packed views only)."""
    accessor = gltf.accessors[index]
    view = gltf.bufferViews[accessor.bufferView]
    dtype = {FLOAT: np.float32, UNSIGNED_BYTE: np.uint8, UNSIGNED_SHORT: np.uint16, 5125: np.uint32}
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[accessor.type]
    start = (view.byteOffset or 0) + (accessor.byteOffset or 0)
    values = np.frombuffer(gltf.binary_blob(), dtype[accessor.componentType], accessor.count * width, start)
    return values.reshape(accessor.count, width)


def _skinned_mesh(gltf, blob, name, mesh, joints, weights, colour):
    normals = np.asarray(mesh.vertex_normals, np.float32)
    attributes = pygltflib.Attributes(
        POSITION=blob.add(np.asarray(mesh.vertices, np.float32), FLOAT, "VEC3", pygltflib.ARRAY_BUFFER, True),
        NORMAL=blob.add(normals / np.linalg.norm(normals, axis=1, keepdims=True), FLOAT, "VEC3",
                        pygltflib.ARRAY_BUFFER),
        JOINTS_0=blob.add(np.asarray(joints, np.uint8), UNSIGNED_BYTE, "VEC4", pygltflib.ARRAY_BUFFER),
        WEIGHTS_0=blob.add(np.asarray(weights, np.float32), FLOAT, "VEC4", pygltflib.ARRAY_BUFFER))
    indices = blob.add(np.asarray(mesh.faces, np.uint16).reshape(-1), UNSIGNED_SHORT, "SCALAR",
                       pygltflib.ELEMENT_ARRAY_BUFFER, True)
    gltf.materials.append(pygltflib.Material(name=name, pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
        baseColorFactor=[*colour, 1.0], metallicFactor=0.0, roughnessFactor=0.8)))
    gltf.meshes.append(pygltflib.Mesh(name=name, primitives=[pygltflib.Primitive(
        attributes=attributes, indices=indices, material=len(gltf.materials) - 1)]))
    gltf.nodes.append(pygltflib.Node(name=name, mesh=len(gltf.meshes) - 1, skin=0))
    return len(gltf.nodes) - 1


def toy_avatar_glb(weight_scale=1.0, bad_accessor=False) -> bytes:
    """A small rigged GLB like avatar.glb: skin on root -> upperarm01.L -> lowerarm01.L, a "body" box on the root,
    an "upper" sleeve tube along the arm, one material per mesh, NORMAL, and a "wave" clip bending the elbow.
    weight_scale != 1 scales every skin weight (unnormalised weights); bad_accessor makes the sleeve's index
    accessor run past its buffer view. Both are for seeing the checks fail."""
    gltf = pygltflib.GLTF2(asset=pygltflib.Asset(version="2.0", generator="smplicit-fit tests"))
    gltf.scene, gltf.buffers = 0, [pygltflib.Buffer()]
    blob = _Blob(gltf)
    for i, (name, offset) in enumerate(zip(TOY_BONES, TOY_OFFSETS)):
        children = [j for j, p in enumerate(TOY_PARENTS) if p == i]
        gltf.nodes.append(pygltflib.Node(name=name, translation=list(offset), children=children or None))
    world = np.cumsum(TOY_OFFSETS, axis=0)  # a chain of translations: each joint's world position
    inverse_binds = np.tile(np.eye(4, dtype=np.float32), (len(TOY_BONES), 1, 1))
    inverse_binds[:, :3, 3] = -world
    gltf.skins.append(pygltflib.Skin(name="avatar", joints=list(range(len(TOY_BONES))), skeleton=0,
                                     inverseBindMatrices=blob.add(inverse_binds.transpose(0, 2, 1), FLOAT, "MAT4")))
    body = trimesh.creation.box(extents=(0.3, 0.6, 0.2))
    body.apply_translation((0.0, 1.1, 0.0))
    body_joints = np.zeros((len(body.vertices), 4), np.uint8)
    body_weights = np.zeros((len(body.vertices), 4), np.float32)
    body_weights[:, 0] = weight_scale
    sleeve = _sleeve_tube(SLEEVE_RINGS)
    sleeve_joints = np.zeros((len(sleeve.vertices), 4), np.uint8)
    sleeve_weights = np.zeros((len(sleeve.vertices), 4), np.float32)
    for ring, pairs in enumerate(SLEEVE_WEIGHTS):
        for k, (joint, weight) in enumerate(pairs):
            sleeve_joints[4 * ring:4 * ring + 4, k] = joint
            sleeve_weights[4 * ring:4 * ring + 4, k] = weight * weight_scale
    scene_nodes = [0, _skinned_mesh(gltf, blob, "body", body, body_joints, body_weights, (0.9, 0.7, 0.6)),
                   _skinned_mesh(gltf, blob, "upper", sleeve, sleeve_joints, sleeve_weights, (0.2, 0.3, 0.8))]
    gltf.scenes = [pygltflib.Scene(name="avatar", nodes=scene_nodes)]
    # The clip: the elbow bends 45 degrees about z and back, over one second.
    times = np.array([[0.0], [0.5], [1.0]], np.float32)
    half = np.radians(45.0) / 2
    rotations = np.array([[0, 0, 0, 1], [0, 0, np.sin(half), np.cos(half)], [0, 0, 0, 1]], np.float32)
    sampler = pygltflib.AnimationSampler(input=blob.add(times, FLOAT, "SCALAR", bounds=True),
                                         output=blob.add(rotations, FLOAT, "VEC4"), interpolation="LINEAR")
    gltf.animations = [pygltflib.Animation(name="wave", samplers=[sampler], channels=[pygltflib.AnimationChannel(
        sampler=0, target=pygltflib.AnimationChannelTarget(node=TOY_BONES.index("lowerarm01.L"), path="rotation"))])]
    if bad_accessor:
        gltf.accessors[gltf.meshes[1].primitives[0].indices].count += 30
    gltf.buffers[0].byteLength = len(blob.data)
    gltf.set_binary_blob(bytes(blob.data))
    return b"".join(gltf.save_to_bytes())


@pytest.fixture(scope="module")
def toy_glb_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("toy") / "avatar.glb"
    path.write_bytes(toy_avatar_glb())
    return str(path)


@pytest.fixture(scope="module")
def toy_blender(toy_glb_path):
    if consumers.blender_available():
        pytest.skip(consumers.blender_available())
    return consumers.blender_check(toy_glb_path, bone="lowerarm01.L", angle_deg=90.0, frames=(0, 12))


# ---------------------------------------------------------------------------------------------------------------
# The validator


def _summary(report):
    return [(m["code"], m.get("pointer"), m["message"]) for m in report["messages"] if m["severity"] <= 1]


@needs_validator
def test_validator_passes_the_toy_avatar():
    report = consumers.validate_glb(toy_avatar_glb())
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, _summary(report)
    assert report["info"]["animationCount"] == 1 and report["info"]["materialCount"] == 2
    assert report["info"]["hasSkins"] is True


@needs_validator
@pytest.mark.parametrize("broken, code", [({"weight_scale": 0.8}, "ACCESSOR_WEIGHTS_NON_NORMALIZED"),
                                          ({"bad_accessor": True}, "ACCESSOR_TOO_LONG")])
def test_validator_catches_a_broken_toy_avatar(broken, code):
    report = consumers.validate_glb(toy_avatar_glb(**broken))
    assert report["numErrors"] > 0 and code in {m["code"] for m in report["messages"]}, _summary(report)


def test_validate_glb_refuses_what_is_not_bytes():
    with pytest.raises(ValueError, match="bytes"):
        consumers.validate_glb("avatar.glb")


# ---------------------------------------------------------------------------------------------------------------
# Blender


def _assert_skinned(report, bone_names):
    """One armature whose bones keep the GLB's joint names; every mesh on it, with one vertex group per joint
    and weights that sum to 1 at every vertex."""
    assert len(report["armatures"]) == 1, report["objects"]
    armature = report["armatures"][0]
    assert set(bone_names) <= set(armature["bone_names"]), sorted(set(bone_names) - set(armature["bone_names"]))
    for name, mesh in report["meshes"].items():
        assert mesh["armature_modifier"] == armature["name"], (name, mesh)
        assert set(mesh["vertex_groups"]) <= set(armature["bone_names"]), name
        assert mesh["vertices_without_group"] == 0, name
        assert abs(mesh["weight_sum_min"] - 1.0) < 1e-3 and abs(mesh["weight_sum_max"] - 1.0) < 1e-3, (name, mesh)
        assert len(mesh["materials"]) == 1, (name, mesh["materials"])


@needs_blender
def test_blender_imports_the_toy_avatar_as_one_armature_with_normalised_weights(toy_blender):
    _assert_skinned(toy_blender, TOY_BONES)
    assert set(toy_blender["meshes"]) == {"body", "upper"}
    assert toy_blender["meshes"]["upper"]["vertex_count"] == 4 * len(SLEEVE_RINGS)  # no vertex merged or split
    assert [a["bones"] for a in toy_blender["actions"]] == [["lowerarm01.L"]]
    bones = {b["name"]: b for b in toy_blender["armatures"][0]["bones"]}
    assert bones["lowerarm01.L"]["parent"] == "upperarm01.L"
    assert np.allclose(bones["lowerarm01.L"]["head"], (TOY_ELBOW_X, 1.4, 0.0), atol=1e-5)  # glTF frame again


@needs_blender
def test_blender_plays_the_toy_clip_as_the_glb_says(toy_blender):
    """At the clip's first key the meshes are where the GLB's data puts them; half a second in (frame 12 at 24
    fps) the elbow is bent 45 degrees about z, carrying the forearm-only rings and leaving the upper arm's."""
    gltf = pygltflib.GLTF2.load_from_bytes(toy_avatar_glb())
    assert toy_blender["fps"] == 24.0
    for mesh in gltf.meshes:
        positions = _accessor(gltf, mesh.primitives[0].attributes.POSITION)
        assert np.abs(toy_blender["meshes"][mesh.name]["frames"][0] - positions).max() < 1e-6, mesh.name
    sleeve = _accessor(gltf, gltf.meshes[1].primitives[0].attributes.POSITION).astype(float)
    half = toy_blender["meshes"]["upper"]["frames"][12]
    turn = np.radians(45.0)
    rotation = np.array([[np.cos(turn), -np.sin(turn), 0], [np.sin(turn), np.cos(turn), 0], [0, 0, 1]])
    elbow = np.array((TOY_ELBOW_X, 1.4, 0.0))
    forearm_only, upper_arm = sleeve[:, 0] > 0.45, sleeve[:, 0] < 0.35
    assert np.abs(half[forearm_only] - ((sleeve[forearm_only] - elbow) @ rotation.T + elbow)).max() < 1e-5
    assert np.abs(half[upper_arm] - sleeve[upper_arm]).max() < 1e-6


@needs_blender
def test_blender_posing_the_elbow_moves_the_forearm_and_nothing_else(toy_blender):
    upper, body = toy_blender["meshes"]["upper"], toy_blender["meshes"]["body"]
    displacement = np.linalg.norm(upper["posed"] - upper["rest"], axis=1)
    on_forearm = upper["rest"][:, 0] > TOY_ELBOW_X
    assert np.all(displacement[on_forearm] > 0.05)  # 90 degrees, every forearm vertex at least 5 cm off the axis
    assert np.all(displacement[~on_forearm] < 1e-5)
    assert upper["displacement"]["moved"] == on_forearm.sum() and upper["displacement"]["moved_unbound"] == 0
    assert upper["displacement"]["rest_mean_x_of_moved"] > TOY_ELBOW_X
    assert np.max(np.linalg.norm(body["posed"] - body["rest"], axis=1)) < 1e-5
    # The elbow stays where it is: points on the rotation axis do not move, so the forearm turns about the elbow.
    assert np.allclose(np.linalg.norm(upper["posed"] - (TOY_ELBOW_X, 1.4, 0.0), axis=1)[on_forearm],
                       np.linalg.norm(upper["rest"] - (TOY_ELBOW_X, 1.4, 0.0), axis=1)[on_forearm], atol=0.03)


@needs_blender
def test_blender_sees_unnormalised_weights(tmp_path):
    path = tmp_path / "avatar.glb"
    path.write_bytes(toy_avatar_glb(weight_scale=0.8))
    report = consumers.blender_check(str(path))
    assert report["meshes"]["body"]["weight_sum_max"] == pytest.approx(0.8, abs=1e-3)
    with pytest.raises(AssertionError):
        _assert_skinned(report, TOY_BONES)


@needs_blender
def test_blender_check_names_the_bones_when_the_bone_is_missing(toy_glb_path):
    with pytest.raises(consumers.ConsumerError, match="lowerarm01.L"):
        consumers.blender_check(toy_glb_path, bone="no-such-bone")


# ---------------------------------------------------------------------------------------------------------------
# The avatar of an outfit as Outfit.save writes it (smplicit_fit/avatar/gltf.py): a long-sleeved top and
# trousers made from their models' prototypes on a posed body (tests/outfit_fixture.py), or the outfit folder
# SMPLICIT_TEST_OUTFIT names (its avatar.glb written again by this checkout's exporter). The outfits that fit,
# photos, repose and edit write are validated where those commands are tested.
ELBOW, RIGHT_ELBOW = "lowerarm01.L", "lowerarm01.R"  # Anny's; the body's left is +x in the glTF frame
STILL_M = 1e-4  # a vertex that must not move stays within 0.1 mm


@pytest.fixture(scope="module")
def fitted_avatar(tmp_path_factory, anny_body):
    """(outfit, path of its avatar.glb, the GLB read back)."""
    from smplicit_fit.outfit import Outfit

    from .outfit_fixture import make_outfit

    if os.environ.get("SMPLICIT_TEST_OUTFIT"):
        outfit = Outfit.load(os.environ["SMPLICIT_TEST_OUTFIT"])
    else:
        outfit = make_outfit(anny_body, {"upper": "longsleeve", "pants": "trousers"})
    folder = tmp_path_factory.mktemp("fitted") / "outfit"
    folder.mkdir()
    outfit.save(str(folder))
    path = folder / "avatar.glb"
    return outfit, str(path), pygltflib.GLTF2().load(str(path))


def _canonical_meshes(outfit) -> dict:
    """{mesh name: (V, 3)} the fitted body and garments in the canonical frame, which is glTF's."""
    from smplicit_fit.geometry.transforms import apply_transform

    to_canonical = np.linalg.inv(outfit.to_scan)
    meshes = {"body": apply_transform(to_canonical, outfit.body_vertices)}
    meshes.update({g.cls: apply_transform(to_canonical, g.vertices) for g in outfit.garments})
    return meshes


@pytest.fixture(scope="module")
def fitted_blender(fitted_avatar):
    if consumers.blender_available():
        pytest.skip(consumers.blender_available())
    _, path, gltf = fitted_avatar
    times = np.unique(np.concatenate([_accessor(gltf, s.input).ravel() for s in gltf.animations[0].samplers]))
    return consumers.blender_check(path, bone=ELBOW, angle_deg=90.0, frames=np.round(times * 24.0).astype(int))


@pytest.mark.slow
@needs_validator
def test_validator_passes_the_fitted_avatar(fitted_avatar):
    outfit, path, _ = fitted_avatar
    with open(path, "rb") as handle:
        report = consumers.validate_glb(handle.read())
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, _summary(report)
    assert report["info"]["hasSkins"] and report["info"]["animationCount"] >= 1
    assert report["info"]["materialCount"] == 1 + len(outfit.garments)


@pytest.mark.slow
@needs_blender
def test_blender_imports_the_fitted_avatar_with_the_body_model_bones(fitted_avatar, fitted_blender):
    outfit, _, gltf = fitted_avatar
    joints = [gltf.nodes[j].name for j in gltf.skins[0].joints]
    _assert_skinned(fitted_blender, joints)
    assert sorted(fitted_blender["armatures"][0]["bone_names"]) == sorted(joints)  # every name kept, none added
    assert {ELBOW, RIGHT_ELBOW, "root", "wrist.L"} <= set(joints)
    fitted = _canonical_meshes(outfit)
    assert set(fitted_blender["meshes"]) == set(fitted)
    for name, vertices in fitted.items():
        assert fitted_blender["meshes"][name]["vertex_count"] == len(vertices), name


@pytest.mark.slow
@needs_blender
def test_blender_opens_the_avatar_in_the_fitted_pose(fitted_avatar, fitted_blender):
    """Blender's skinning of our rig agrees with ours: as Blender opens the file (the clip on its first frame)
    the meshes are the fitted ones, and at the clip's other keys they are not."""
    fitted = _canonical_meshes(fitted_avatar[0])
    opened = max(np.abs(m["imported"] - fitted[n]).max() for n, m in fitted_blender["meshes"].items())
    assert opened < 1e-3, opened
    frames = fitted_blender["meshes"]["body"]["frames"]
    errors = {f: max(np.abs(m["frames"][f] - fitted[n]).max() for n, m in fitted_blender["meshes"].items())
              for f in frames}
    assert max(errors.values()) > 0.05, errors  # the clip's other poses are elsewhere


def _forearm_rotation(report, bone_name, angle_deg):
    """The rigid map (points (N, 3) -> (N, 3)) that rotating bone_name about its own X makes in the glTF frame."""
    from scipy.spatial.transform import Rotation

    bone = {b["name"]: b for b in report["armatures"][0]["bones"]}[bone_name]
    head, axis = np.array(bone["head"]), np.array(bone["axes"]["X"])
    rotation = Rotation.from_rotvec(axis / np.linalg.norm(axis) * np.radians(angle_deg)).as_matrix()
    return lambda points: (points - head) @ rotation.T + head, bone


@pytest.mark.slow
@needs_blender
def test_posing_the_left_elbow_moves_the_left_sleeve_with_the_forearm_and_nothing_on_the_right(fitted_blender):
    rotate, elbow = _forearm_rotation(fitted_blender, ELBOW, 90.0)
    bones = {b["name"]: b for b in fitted_blender["armatures"][0]["bones"]}
    right_elbow_x = bones[RIGHT_ELBOW]["head"][0]
    assert elbow["head"][0] > 0.1 and right_elbow_x < -0.1  # the left arm on +x
    for name in ("upper", "body"):
        mesh = fitted_blender["meshes"][name]
        rest, posed = mesh["rest"], mesh["posed"]
        # The sleeve (and the arm) beyond the elbow: past it along the forearm and on its side of the body.
        along = (rest - elbow["head"]) @ np.array(elbow["axes"]["Y"])
        forearm = (rest[:, 0] > elbow["head"][0]) & (along > 0.05)
        assert forearm.sum() > 50, (name, forearm.sum())
        moved = np.linalg.norm(posed - rest, axis=1)
        assert np.mean(moved[forearm] > MOVED_M) > 0.95, name
        follows = np.linalg.norm(posed[forearm] - rotate(rest[forearm]), axis=1) < 0.01
        assert np.mean(follows) > (0.9 if name == "upper" else 0.99), (name, np.mean(follows))
        right = rest[:, 0] < right_elbow_x
        assert right.sum() > 50 and moved[right].max() < STILL_M, name
    for name, mesh in fitted_blender["meshes"].items():
        if name not in ("upper", "body"):
            assert mesh["displacement"]["moved"] == 0 and mesh["displacement"]["max_displacement"] < STILL_M, name


def _behind(surface, points, depth_m) -> float:
    """Fraction of points (N, 3) deeper than depth_m behind the surface: behind the nearest face, by its normal
    (a sign that holds on an open patch such as the forearm's, where a ray count would not)."""
    closest, _, face = trimesh.proximity.closest_point(surface, points)
    signed = np.einsum("ij,ij->i", points - closest, surface.face_normals[face])
    return float(np.mean(signed < -depth_m))


@pytest.mark.slow
@needs_blender
def test_posing_the_left_elbow_keeps_the_sleeve_outside_the_forearm(fitted_blender):
    body, upper = fitted_blender["meshes"]["body"], fitted_blender["meshes"]["upper"]
    sleeve = upper["moving_weight"] > 0.5
    forearm = (body["moving_weight"][body["triangles"]] > 0.5).all(axis=1)
    assert sleeve.sum() > 50 and forearm.sum() > 50
    inside = {}
    for pose in ("rest", "posed"):
        surface = trimesh.Trimesh(body[pose], body["triangles"][forearm], process=False)
        inside[pose] = _behind(surface, upper[pose][sleeve], 0.002)
    assert inside["posed"] < 0.01 and inside["posed"] < inside["rest"] + 0.01, inside
