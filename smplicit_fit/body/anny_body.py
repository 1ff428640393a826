"""Anny (Apache-2.0 code, CC0 MakeHuman data) behind the body-model interface: the default, shipped body.

Anny is built z-up facing -y with an A-pose rest; here it is rotated into the canonical frame and
its pose is re-expressed relative to a shape-dependent T-pose, so that a zero pose means the same
thing as for SMPL: arms horizontal, legs as in the rest pose.
"""
import logging
import sys
import warnings

import numpy as np
import roma
import torch

from ..errors import InputError
from ..geometry.transforms import rotation_between_torch
from .base import BodyModel, BodyOutput, Rig, UVLayout
from .joints import FITTING_JOINTS
from .parts import parts_from_weights

# Eyes and tongue are separate closed shells inside the head; without them the body is one
# watertight surface, which inside/outside tests and distance fields rely on.
ANNY_TOPOLOGY = "anny-noeyes-notongue"

DEFAULT_PHENOTYPES = {"gender": 0.5, "age": 0.7, "muscle": 0.5, "weight": 0.5, "height": 0.4, "proportions": 0.5}

# Fitting joint -> the Anny bones its rotation drives (the first one's head is the joint's position,
# except for the toes, whose joint is the mean of the five toe bases). Other bones follow their parents.
JOINT_BONES = {
    "pelvis": ["root"],
    "spine1": ["spine04"],
    "spine2": ["spine02"],
    "spine3": ["spine01"],
    "neck": ["neck01"],
    "head": ["head"],
}
for _side, _s in (("left", "L"), ("right", "R")):
    JOINT_BONES.update(
        {
            f"{_side}_hip": [f"upperleg01.{_s}"],
            f"{_side}_knee": [f"lowerleg01.{_s}"],
            f"{_side}_ankle": [f"foot.{_s}"],
            f"{_side}_foot": [f"toe{k}-1.{_s}" for k in range(1, 6)],
            f"{_side}_collar": [f"clavicle.{_s}"],
            f"{_side}_shoulder": [f"upperarm01.{_s}"],
            f"{_side}_elbow": [f"lowerarm01.{_s}"],
            f"{_side}_wrist": [f"wrist.{_s}"],
        }
    )

# Arm bones straightened along +-x for the T-pose: (bone, bone whose head ends its direction).
T_POSE_CHAIN = [("upperarm01", "lowerarm01"), ("lowerarm01", "wrist"), ("wrist", "finger3-1")]

# Anny (x, y, z) -> canonical (x, z, -y): a rotation of -90 degrees about x.
ANNY_TO_CANONICAL = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def _bone_part(label: str) -> str:
    side = "l" if label.endswith(".L") else "r"
    stem = label.split(".")[0]
    if stem.startswith(("upperarm",)):
        return f"upperarm_{side}"
    if stem.startswith("lowerarm"):
        return f"lowerarm_{side}"
    if stem.startswith(("wrist", "finger", "metacarpal")):
        return f"hand_{side}"
    if stem.startswith("upperleg"):
        return f"upperleg_{side}"
    if stem.startswith("lowerleg"):
        return f"lowerleg_{side}"
    if stem.startswith(("foot", "toe")):
        return f"foot_{side}"
    if stem.startswith("neck"):
        return "neck"
    if stem.startswith(("head", "eye", "jaw", "tongue")):
        return "head"
    return "torso"  # root, pelvis, spine, clavicles, shoulders


class _FirstBuildNotice(logging.Handler):
    """Tells the user, once, that Anny is building its cache (about a minute, ~800 MB on disk)."""

    def __init__(self):
        super().__init__(level=logging.INFO)
        self.said = False

    def emit(self, record):
        if not self.said and "No cached model data found" in record.getMessage():
            self.said = True
            print(
                "Building the Anny body-model cache (first use only; about a minute and ~800 MB; "
                "set ANNY_CACHE_DIR to choose where)...",
                file=sys.stderr,
                flush=True,
            )


def _load_anny(dtype):
    try:
        import anny
        from anny.models import model_data
    except ImportError as error:  # pragma: no cover - install problem
        raise InputError(f"the Anny body model is not installed ({error}); run `make demo` or `pip install anny`")
    notice = _FirstBuildNotice()
    logger = logging.getLogger(model_data.__name__)
    previous_level = logger.level
    logger.addHandler(notice)
    logger.setLevel(logging.INFO)
    try:
        model = anny.Anny(topology=ANNY_TOPOLOGY, skinning_method="lbs")
    finally:
        logger.removeHandler(notice)
        logger.setLevel(previous_level)
    return model.to(dtype)


class AnnyBody(BodyModel):
    """Anny with phenotype shape (B, 6) in [0, 1] and the 22 fitting joints as pose."""

    name = "anny"
    bounded_shape = True  # phenotypes in [0, 1]

    def __init__(self, dtype: torch.dtype = torch.float32):
        super().__init__()
        self._shape_cache = None  # (shape, thread count, its _shape_terms) of the last constant shape
        self._sparse = None  # the skin weights as a sparse matrix (`_sparse_weights`)
        self.model = _load_anny(dtype)
        self.prior.to(dtype)
        labels = list(self.model.bone_labels)
        parents = [int(p) for p in self.model.bone_parents]
        if any(p >= i for i, p in enumerate(parents[1:], start=1)):
            raise RuntimeError("Anny bones are expected in parent-first order")
        self.shape_names = tuple(self.model.phenotype_labels)
        bone = {label: i for i, label in enumerate(labels)}
        n_bones = len(labels)

        # Which fitting joint drives each bone (-1: none) and how joint positions are read off bone heads.
        bone_joint = torch.full((n_bones,), -1, dtype=torch.long)
        joint_heads = torch.zeros(len(FITTING_JOINTS), n_bones, dtype=dtype)
        for j, name in enumerate(FITTING_JOINTS):
            driven = [bone[b] for b in JOINT_BONES[name]]
            bone_joint[driven] = j
            anchors = driven if name.endswith("_foot") else driven[:1]
            joint_heads[j, anchors] = 1.0 / len(anchors)
        self.register_buffer("bone_joint", bone_joint)
        self.register_buffer("joint_heads", joint_heads)
        self.register_buffer("parent_index", torch.tensor([0] + parents[1:], dtype=torch.long))
        self.register_buffer("is_root", torch.tensor([True] + [False] * (n_bones - 1)))

        # The T-pose: for each side, three straightened bones; every other bone inherits the world rotation of
        # its nearest straightened ancestor (slot 0 = identity, then 1 + 3 * side + link).
        self.t_links = []
        for side, (suffix, sign) in enumerate(((".L", 1.0), (".R", -1.0))):
            for link, (start, end) in enumerate(T_POSE_CHAIN):
                self.t_links.append((bone[start + suffix], bone[end + suffix], sign))
        link_of_bone = {b: k for k, (b, _, _) in enumerate(self.t_links)}
        t_slot = torch.zeros(n_bones, dtype=torch.long)
        own_slot = torch.zeros(n_bones, dtype=torch.long)
        for i in range(n_bones):
            if i in link_of_bone:
                own_slot[i] = 1 + link_of_bone[i]
                t_slot[i] = own_slot[i]
            elif i > 0:
                t_slot[i] = t_slot[parents[i]]
        self.register_buffer("t_slot", t_slot)
        self.register_buffer("t_own_slot", own_slot)

        self.register_buffer("to_canonical", torch.tensor(ANNY_TO_CANONICAL, dtype=dtype))
        weights = self.model.dense_vertex_bone_weights.to(dtype)
        self.register_buffer("weights", weights)
        self.faces = self.model.faces.cpu().numpy().astype(np.int64)
        self.uv = UVLayout(
            coords=self.model.texture_coordinates.detach().cpu().numpy().astype(np.float32),
            faces=self.model.face_texture_coordinate_indices.cpu().numpy().astype(np.int64),
        )
        self.part_labels = parts_from_weights(weights.cpu().numpy(), [_bone_part(b) for b in labels])
        self.bone_labels = labels

    @property
    def dtype(self):
        return self.weights.dtype

    def default_shape(self, batch: int = 1) -> torch.Tensor:
        values = torch.tensor([DEFAULT_PHENOTYPES[n] for n in self.shape_names], dtype=self.dtype)
        return values.expand(batch, -1).clone()

    # --- internals ----------------------------------------------------------------------------------------
    def _rest_model(self, shape):
        empty = shape.new_zeros(shape.shape[0], 0)
        coeffs = self.model._get_phenotype_blendshape_coefficients(shape, empty, empty)
        rest = self.model.get_rest_model(coeffs)
        return rest["rest_vertices"], rest["rest_bone_poses"]

    def _shape_terms(self, shape):
        """Rest vertices, rest bone poses and the T-pose rotations of a shape (B, 6). Those of a shape that needs
        no gradient are kept for the next call with the same values: a pose-only stage poses one shape a
        hundred times, and the canonical bodies of a step share the posed body's shape."""
        constant = not (torch.is_grad_enabled() and shape.requires_grad)
        cached = self._shape_cache
        # Kept per thread count too: computed on another number of threads, the terms can differ in the last
        # bit, and a one-thread task (fitting.parallel) must see what it would compute itself.
        threads = torch.get_num_threads()
        if (constant and cached is not None and cached[0].shape == shape.shape and cached[0].dtype == shape.dtype
                and cached[1] == threads and torch.equal(cached[0], shape)):
            return cached[2]
        rest_vertices, rest_bone_poses = self._rest_model(shape)
        terms = (rest_vertices, rest_bone_poses, *self._t_pose_rotations(rest_bone_poses))
        self._shape_cache = (shape.detach().clone(), threads, terms) if constant else None
        return terms

    def _identity_heads(self, rest_bone_poses):
        batch, n_bones = rest_bone_poses.shape[:2]
        eye = torch.eye(4, dtype=rest_bone_poses.dtype).expand(batch, n_bones, 4, 4)
        _, poses = self.model.get_bone_transforms(eye, rest_bone_poses)
        return poses[..., :3, 3]

    def _t_pose_rotations(self, rest_bone_poses):
        """World rotations A (B, bones, 3, 3) of the T-pose relative to Anny's identity pose, and each bone's own
        local part R_T (so that A_bone = A_parent R_T,bone), both in Anny's frame."""
        heads = self._identity_heads(rest_bone_poses)
        batch = heads.shape[0]
        eye = torch.eye(3, dtype=heads.dtype).expand(batch, 3, 3)
        world = [eye]
        local = [eye]
        for k, (start, end, sign) in enumerate(self.t_links):
            parent_world = world[-1] if k % 3 else eye
            direction = (parent_world @ (heads[:, end] - heads[:, start])[..., None])[..., 0]
            target = torch.tensor([sign, 0.0, 0.0], dtype=heads.dtype).expand_as(direction)
            own_world = rotation_between_torch(direction, target) @ parent_world
            world.append(own_world)
            local.append(parent_world.transpose(-1, -2) @ own_world)
        world = torch.stack(world, 1)
        local = torch.stack(local, 1)
        return world[:, self.t_slot], local[:, self.t_own_slot]

    def _bone_deltas(self, pose, world_t, local_t):
        """Anny delta transforms (B, bones, 4, 4) for a pose relative to the T-pose (given by its rotations)."""
        batch = pose.shape[0]
        c = self.to_canonical
        user = c.T @ roma.rotvec_to_rotmat(pose) @ c  # (B, J, 3, 3) in Anny's frame
        eye = torch.eye(3, dtype=pose.dtype).expand(batch, len(self.bone_labels), 3, 3)
        driven = (self.bone_joint >= 0)[None, :, None, None]
        user_per_bone = torch.where(driven, user[:, self.bone_joint.clamp_min(0)], eye)
        parent_t = torch.where(self.is_root[None, :, None, None], eye, world_t[:, self.parent_index])
        # The user rotation acts in the T-posed parent's world-aligned axes: D = A_p^T R_user A_p R_T.
        rotation = parent_t.transpose(-1, -2) @ user_per_bone @ parent_t @ local_t
        delta = torch.zeros(batch, rotation.shape[1], 4, 4, dtype=pose.dtype)
        delta[..., :3, :3] = rotation
        delta[..., 3, 3] = 1.0
        return delta

    def _blend(self, bone_maps):
        """Per-vertex maps (B, V, 3, 4): each vertex's skin-weighted sum of the bone maps (B, bones, 3, 4).

        A vertex follows at most 9 of the 104 bones (2.5 on average), so the weights are multiplied as a
        sparse matrix: a tenth of the dense product's work, forward and backward (a body step's largest
        products). Row by row, so the sums do not depend on the thread count."""
        batch, bones = bone_maps.shape[:2]
        flat = bone_maps.reshape(batch, bones, 12).transpose(0, 1).reshape(bones, batch * 12)
        blended = self._sparse_weights() @ flat  # (V, B * 12)
        return blended.reshape(-1, batch, 3, 4).transpose(0, 1)

    def _sparse_weights(self) -> torch.Tensor:
        """The skin weights (V, bones) as a CSR matrix, made again if the module's dtype changed."""
        if self._sparse is None or self._sparse.dtype != self.weights.dtype:
            with warnings.catch_warnings():  # "sparse CSR support is in beta": products with dense matrices
                warnings.simplefilter("ignore", UserWarning)
                self._sparse = self.weights.to_sparse_csr()
        return self._sparse

    # --- interface ----------------------------------------------------------------------------------------
    def forward(self, shape, pose, transl=None) -> BodyOutput:
        batch = max(shape.shape[0], pose.shape[0])
        pose = pose.to(self.dtype).expand(batch, -1, -1)
        # One shape for several poses: its terms once, then broadcast.
        terms = self._shape_terms(shape.to(self.dtype))
        rest_vertices, rest_bone_poses, world_t, local_t = (t.expand(batch, *t.shape[1:]) for t in terms)
        delta = self._bone_deltas(pose, world_t, local_t)
        bone_transforms, bone_poses = self.model.get_bone_transforms(delta, rest_bone_poses)
        c = self.to_canonical
        # Into the canonical frame: rest and posed points both rotate by C, so each map becomes C M C^T; done
        # per bone before blending: the same sum, and the products on 104 bones instead of 13,348 vertices.
        bone_linear = c @ bone_transforms[..., :3, :3] @ c.T
        bone_shift = bone_transforms[..., :3, 3] @ c.T
        blended = self._blend(torch.cat([bone_linear, bone_shift[..., None]], -1))
        linear, translation = blended[..., :3], blended[..., 3]
        if transl is not None:
            translation = translation + transl.to(self.dtype).expand(batch, 3)[:, None, :]
        transforms = torch.cat([linear, translation[..., None]], dim=-1)
        rest_canonical = rest_vertices.expand(batch, -1, -1) @ c.T
        vertices = (linear @ rest_canonical[..., None])[..., 0] + translation
        joints = torch.einsum("jb,nbk->njk", self.joint_heads, bone_poses[..., :3, 3]) @ c.T
        if transl is not None:
            joints = joints + transl.to(self.dtype).expand(batch, 3)[:, None, :]
        return BodyOutput(vertices=vertices, joints=joints, transforms=transforms)

    def rig(self, shape, poses, transl=None) -> Rig:
        """Anny's own 104 bones, bound in its rest (the A-pose, root where Anny's data puts it): Anny skins its
        rest vertices with bone_poses @ inv(rest_bone_poses), so those two, turned into the canonical frame,
        are the rig's bind and posed world transforms, and its weights the skin weights as they are."""
        with torch.no_grad():
            shape = shape.to(self.dtype)
            rest_vertices, rest_bone_poses, world_t, local_t = self._shape_terms(shape)
            poses = poses.to(self.dtype)
            count = poses.shape[0]
            delta = self._bone_deltas(poses, world_t.expand(count, -1, -1, -1), local_t.expand(count, -1, -1, -1))
            _, bone_poses = self.model.get_bone_transforms(delta, rest_bone_poses.expand(count, -1, -1, -1))
            frame = torch.eye(4, dtype=self.dtype)
            frame[:3, :3] = self.to_canonical
            world = frame @ bone_poses
            if transl is not None:
                world[..., :3, 3] += transl.to(self.dtype).reshape(1, 1, 3)
            parents = [int(p) for p in self.model.bone_parents]
            return Rig(list(self.bone_labels), [-1] + parents[1:], (frame @ rest_bone_poses[0]).double().numpy(),
                       world.double().numpy(), self.weights.double().numpy(),
                       (rest_vertices[0] @ self.to_canonical.T).double().numpy())

    def rest_pose(self, shape):
        """Anny's own A-pose (all deltas identity) as a pose relative to the T-pose: R_user = A_p R_T^T A_p^T."""
        _, rest_bone_poses = self._rest_model(shape.to(self.dtype))
        world_t, local_t = self._t_pose_rotations(rest_bone_poses)
        batch = shape.shape[0]
        eye = torch.eye(3, dtype=self.dtype).expand(batch, len(self.bone_labels), 3, 3)
        parent_t = torch.where(self.is_root[None, :, None, None], eye, world_t[:, self.parent_index])
        user = parent_t @ local_t.transpose(-1, -2) @ parent_t.transpose(-1, -2)
        first_bone = [int((self.bone_joint == j).nonzero()[0]) for j in range(len(FITTING_JOINTS))]
        c = self.to_canonical
        return roma.rotmat_to_rotvec(c @ user[:, first_bone] @ c.T)
