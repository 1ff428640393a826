"""avatar.glb: the outfit as one rigged glTF 2.0 character (pygltflib), which Blender, three.js and game
engines pose and animate.

One skin: the body model's bones as a node tree under an `avatar` node, in the fitted pose (the pose the
file opens in), with inverse bind matrices for the rig's bind pose. Mesh nodes named after their classes
(`body`, `upper`, `pants`, ...) at the scene's root, each skinned (four influences), with normals and one
material (the scan's or photos' colours where there are any, else the class colour). One animation clip,
`pose`, runs through the rig's poses (the A-pose, the fitted pose, a step) and back. Metres, +Y up, facing
+Z: the canonical frame is glTF's own.
"""
import numpy as np
import pygltflib
import trimesh
from scipy.spatial.transform import Rotation

from .. import __version__
from .rigging import INFLUENCES, Avatar, influences

SECONDS_PER_POSE = 1.0
# Each pose is held this long before the clip moves on: a viewer that opens on a frame just after the clip's
# start (Blender opens on frame 1, 1/24 s in) then shows the first pose as it is, not part way to the next.
HOLD_SECONDS = 0.25


def avatar_glb(avatar: Avatar) -> bytes:
    """The binary glTF of an avatar (`rigging.build_avatar`)."""
    writer = _Writer()
    rig = avatar.rig
    local = _local_transforms(rig.world, rig.parents)  # (K, N, 4, 4)
    bone_nodes = []
    for index, name in enumerate(rig.bone_names):
        translation, rotation = _trs(local[0, index])
        bone_nodes.append(writer.node(pygltflib.Node(name=name, translation=translation, rotation=rotation)))
    for index, parent in enumerate(rig.parents):
        if parent >= 0:
            writer.gltf.nodes[bone_nodes[parent]].children.append(bone_nodes[index])
    roots = [bone_nodes[i] for i, p in enumerate(rig.parents) if p < 0]
    armature = writer.node(pygltflib.Node(name="avatar", children=roots))
    inverse_bind = np.linalg.inv(rig.bind_world)
    skin = pygltflib.Skin(name="avatar", joints=bone_nodes, skeleton=armature,
                          inverseBindMatrices=writer.accessor(_column_major(inverse_bind), "MAT4"))
    writer.gltf.skins.append(skin)
    scene_nodes = [armature]
    for mesh in avatar.meshes:
        scene_nodes.append(writer.node(pygltflib.Node(name=mesh.name, mesh=writer.mesh(mesh), skin=0)))
    if len(avatar.clip) > 1:
        writer.animation(avatar.clip, local, bone_nodes)
    writer.gltf.scenes.append(pygltflib.Scene(name="outfit", nodes=scene_nodes))
    writer.gltf.scene = 0
    return writer.finish()


def _local_transforms(world: np.ndarray, parents: list) -> np.ndarray:
    """Each bone's transform (K, N, 4, 4) relative to its parent's (the root's relative to the scene)."""
    local = world.copy()
    for index, parent in enumerate(parents):
        if parent >= 0:
            local[:, index] = np.linalg.inv(world[:, parent]) @ world[:, index]
    return local


def _trs(matrix: np.ndarray):
    """(translation [3], unit quaternion [x, y, z, w]) of a rigid 4x4 transform."""
    rotation = Rotation.from_matrix(matrix[:3, :3]).as_quat()
    return [float(v) for v in matrix[:3, 3]], [float(v) for v in rotation / np.linalg.norm(rotation)]


def _column_major(matrices: np.ndarray) -> np.ndarray:
    """(N, 4, 4) matrices as glTF stores them: (N, 16) column by column."""
    return np.ascontiguousarray(np.transpose(matrices, (0, 2, 1)).reshape(-1, 16))


def _linear(srgb) -> np.ndarray:
    """sRGB 0-255 -> linear 0-1: glTF's colour factors and vertex colours are linear."""
    c = np.asarray(srgb, np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


class _Writer:
    """A glTF document and its one binary buffer, built accessor by accessor."""

    def __init__(self):
        self.gltf = pygltflib.GLTF2(asset=pygltflib.Asset(version="2.0", generator=f"smplicit-fit {__version__}"))
        self.blob = bytearray()

    def node(self, node: pygltflib.Node) -> int:
        self.gltf.nodes.append(node)
        return len(self.gltf.nodes) - 1

    def accessor(self, array: np.ndarray, kind: str, target: int | None = None, bounds: bool = False,
                 normalized: bool = False) -> int:
        """An accessor over a new buffer view holding `array` (rows of one element each)."""
        component = {np.dtype(np.float32): pygltflib.FLOAT, np.dtype(np.uint32): pygltflib.UNSIGNED_INT,
                     np.dtype(np.uint16): pygltflib.UNSIGNED_SHORT, np.dtype(np.uint8): pygltflib.UNSIGNED_BYTE}
        array = np.ascontiguousarray(array)
        if array.dtype == np.float64:
            array = array.astype(np.float32)
        while len(self.blob) % 4:
            self.blob.append(0)
        view = pygltflib.BufferView(buffer=0, byteOffset=len(self.blob), byteLength=array.nbytes, target=target)
        self.blob.extend(array.tobytes())
        self.gltf.bufferViews.append(view)
        rows = array.reshape(array.shape[0], -1)
        accessor = pygltflib.Accessor(bufferView=len(self.gltf.bufferViews) - 1,
                                      componentType=component[array.dtype], count=int(array.shape[0]), type=kind,
                                      normalized=normalized or None)
        if bounds:
            accessor.min = [float(v) for v in rows.min(0)]
            accessor.max = [float(v) for v in rows.max(0)]
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1

    def mesh(self, mesh) -> int:
        """A skinned mesh with its normals and material; returns its index."""
        vertices = np.asarray(mesh.vertices, np.float32)
        joints, weights = influences(mesh.weights)
        normals = _unit_normals(vertices, mesh.faces)
        attributes = pygltflib.Attributes(
            POSITION=self.accessor(vertices, "VEC3", pygltflib.ARRAY_BUFFER, bounds=True),
            NORMAL=self.accessor(normals, "VEC3", pygltflib.ARRAY_BUFFER),
            JOINTS_0=self.accessor(joints.astype(np.uint8 if joints.max() < 256 else np.uint16), f"VEC{INFLUENCES}",
                                   pygltflib.ARRAY_BUFFER),
            WEIGHTS_0=self.accessor(_unit_rows(weights), f"VEC{INFLUENCES}", pygltflib.ARRAY_BUFFER),
        )
        colour = _linear(mesh.colour)
        if mesh.vertex_colours is not None:
            attributes.COLOR_0 = self.accessor(_linear(mesh.vertex_colours).astype(np.float32), "VEC3",
                                               pygltflib.ARRAY_BUFFER)
            colour = np.ones(3)
        material = pygltflib.Material(
            name=mesh.name, doubleSided=mesh.name != "body",
            pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
                baseColorFactor=[*map(float, colour), 1.0], metallicFactor=0.0, roughnessFactor=0.85))
        self.gltf.materials.append(material)
        indices = self.accessor(np.asarray(mesh.faces, np.uint32).reshape(-1), "SCALAR",
                                pygltflib.ELEMENT_ARRAY_BUFFER)
        primitive = pygltflib.Primitive(attributes=attributes, indices=indices,
                                        material=len(self.gltf.materials) - 1)
        self.gltf.meshes.append(pygltflib.Mesh(name=mesh.name, primitives=[primitive]))
        return len(self.gltf.meshes) - 1

    def animation(self, clip: list, local: np.ndarray, bone_nodes: list) -> None:
        """One clip through the poses numbered in `clip` and back to the first: each pose SECONDS_PER_POSE after
        the one before, held HOLD_SECONDS, on every bone's rotation and on the translations that change (the
        roots')."""
        order = [k for k in clip for _ in range(2)] + [clip[0]]
        times = np.array([SECONDS_PER_POSE * k + HOLD_SECONDS * hold for k in range(len(clip)) for hold in (0, 1)]
                         + [SECONDS_PER_POSE * len(clip)], np.float32)
        time_accessor = self.accessor(times, "SCALAR", bounds=True)
        animation = pygltflib.Animation(name="pose")
        for index, node in enumerate(bone_nodes):
            quaternions = np.array([_trs(local[k, index])[1] for k in order], np.float32)
            # The shorter way round between keys: q and -q are one rotation, and slerp follows the sign.
            for k in range(1, len(quaternions)):
                if np.dot(quaternions[k - 1], quaternions[k]) < 0:
                    quaternions[k] = -quaternions[k]
            self._channel(animation, time_accessor, quaternions, "VEC4", node, "rotation")
            translations = local[order, index, :3, 3]
            if np.ptp(translations, axis=0).max() > 1e-6:
                self._channel(animation, time_accessor, translations.astype(np.float32), "VEC3", node,
                              "translation")
        self.gltf.animations.append(animation)

    def _channel(self, animation, times: int, values: np.ndarray, kind: str, node: int, path: str) -> None:
        animation.samplers.append(pygltflib.AnimationSampler(input=times, output=self.accessor(values, kind),
                                                             interpolation="LINEAR"))
        animation.channels.append(pygltflib.AnimationChannel(
            sampler=len(animation.samplers) - 1, target=pygltflib.AnimationChannelTarget(node=node, path=path)))

    def finish(self) -> bytes:
        while len(self.blob) % 4:
            self.blob.append(0)
        self.gltf.buffers.append(pygltflib.Buffer(byteLength=len(self.blob)))
        self.gltf.set_binary_blob(bytes(self.blob))
        return b"".join(self.gltf.save_to_bytes())


def _unit_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit vertex normals (V, 3) float32; a vertex on no face (or degenerate ones only) gets +Y."""
    normals = trimesh.Trimesh(vertices, faces, process=False).vertex_normals.astype(np.float64)
    length = np.linalg.norm(normals, axis=1)
    normals[length < 0.5] = (0.0, 1.0, 0.0)
    return _unit_rows(normals)


def _unit_rows(values: np.ndarray) -> np.ndarray:
    """Rows scaled in float32 so that they sum (weights) or square-sum (normals) to 1 as float32 readers check."""
    values = np.asarray(values, np.float64)
    if values.shape[1] == 4:  # weights: renormalised in the stored precision
        out = values.astype(np.float32)
        out /= out.sum(1, keepdims=True)
        return out
    out = values / np.linalg.norm(values, axis=1, keepdims=True)
    return out.astype(np.float32)
