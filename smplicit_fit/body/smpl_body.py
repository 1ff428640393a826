"""SMPL / SMPL-X from the user's own licensed model file (.pkl or .npz), through the `smplx` package.

No SMPL file ships with the project. The file's buffers are loaded by smplx; the forward pass is
written with smplx's own LBS functions so that the per-vertex skinning maps, which garment posing
needs, are available. SMPL's frame is the canonical frame (y up, facing +z) and its zero pose is
the T-pose, so nothing is converted.
"""
import os
import pickle

import numpy as np
import torch

from ..errors import InputError
from .base import BodyModel, BodyOutput, Rig, UVLayout
from .joints import FITTING_JOINTS
from .parts import parts_from_weights

REQUIRED_KEYS = ("v_template", "shapedirs", "posedirs", "J_regressor", "weights", "kintree_table", "f")

SMPL_EXTRA_JOINTS = ("left_hand", "right_hand")


def _joint_part(name: str) -> str:
    side = "l" if name.startswith("left") else "r"
    if name in ("pelvis", "spine1", "spine2", "spine3") or name.endswith("_collar"):
        return "torso"
    if name.endswith("_hip"):
        return f"upperleg_{side}"
    if name.endswith("_knee"):
        return f"lowerleg_{side}"
    if name.endswith(("_ankle", "_foot")):
        return f"foot_{side}"
    if name.endswith("_shoulder"):
        return f"upperarm_{side}"
    if name.endswith("_elbow"):
        return f"lowerarm_{side}"
    if name == "neck":
        return "neck"
    if name in ("head", "jaw") or "eye" in name:
        return "head"
    return f"hand_{side}"  # wrists, hands, fingers


def read_model_file(path: str) -> dict:
    """The arrays of a SMPL-family model file as a dict; one-line errors for the usual problems."""
    if not os.path.isfile(path):
        raise InputError(f"SMPL model file not found: {path}")
    try:
        if path.endswith(".npz"):
            with np.load(path, allow_pickle=True) as archive:
                data = {key: archive[key] for key in archive.files}
        elif path.endswith(".pkl"):
            with open(path, "rb") as handle:
                data = pickle.load(handle, encoding="latin1")
        else:
            raise InputError(f"SMPL model file must be .pkl or .npz: {path}")
    except ModuleNotFoundError as error:
        raise InputError(
            f"{path} was saved with {error.name!r} objects; convert it to .npz with plain numpy arrays first"
        )
    except (OSError, pickle.UnpicklingError, ValueError, EOFError) as error:
        raise InputError(f"cannot read SMPL model file {path}: {error}")
    missing = [key for key in REQUIRED_KEYS if key not in data]
    if missing:
        raise InputError(f"{path} is not a SMPL-family model file: missing {', '.join(missing)}")
    return {key: (np.asarray(value) if key != "vertex_ids" else value) for key, value in data.items()}


def _cylindrical_uv(vertices: np.ndarray) -> UVLayout:
    """A stand-in UV layout for files without one: azimuth about the vertical axis and height."""
    u = (np.arctan2(vertices[:, 0], vertices[:, 2]) / (2 * np.pi) + 0.5).astype(np.float32)
    v = ((vertices[:, 1] - vertices[:, 1].min()) / np.ptp(vertices[:, 1])).astype(np.float32)
    return UVLayout(coords=np.stack([u, v], 1), faces=None)


class SMPLBody(BodyModel):
    """SMPL (betas (B, 10)) or SMPL-X from a user file; pose (B, 22, 3) are SMPL's own first 22 joints."""

    def __init__(self, path: str, kind: str = "smpl", num_betas: int = 10, dtype: torch.dtype = torch.float32):
        super().__init__()
        import smplx
        from smplx.utils import Struct

        data = read_model_file(path)
        self.name = f"{kind}:{os.path.abspath(path)}"
        try:
            if kind == "smplx":
                model = smplx.SMPLX(
                    model_path=path,
                    data_struct=Struct(**data),
                    num_betas=num_betas,
                    use_pca=False,
                    use_face_contour=False,
                    dtype=dtype,
                )
            else:
                model = smplx.SMPL(model_path=path, data_struct=Struct(**data), num_betas=num_betas, dtype=dtype)
        except (AttributeError, KeyError, IndexError, RuntimeError, ValueError) as error:
            raise InputError(f"{path} does not load as a {kind.upper()} model: {error}")
        self.kind = kind
        self.register_buffer("v_template", model.v_template.to(dtype))
        self.register_buffer("shapedirs", model.shapedirs.to(dtype))
        self.register_buffer("posedirs", model.posedirs.to(dtype))
        self.register_buffer("J_regressor", model.J_regressor.to(dtype))
        self.register_buffer("parents", model.parents.long())
        self.register_buffer("lbs_weights", model.lbs_weights.to(dtype))
        self.prior.to(dtype)
        self.num_model_joints = int(self.parents.shape[0])
        self.shape_names = tuple(f"beta{i}" for i in range(model.num_betas))
        self.faces = np.asarray(model.faces, dtype=np.int64)

        if kind == "smplx":
            from smplx.joint_names import JOINT_NAMES

            joint_names = list(JOINT_NAMES[: self.num_model_joints])
        else:
            joint_names = list(FITTING_JOINTS) + list(SMPL_EXTRA_JOINTS)
        if len(joint_names) != self.num_model_joints:
            raise InputError(
                f"{path}: expected {len(joint_names)} joints for {kind.upper()}, found {self.num_model_joints}"
            )
        self.joint_names_all = joint_names
        weights = self.lbs_weights.cpu().numpy()
        self.part_labels = parts_from_weights(weights, [_joint_part(n) for n in joint_names])
        if "vt" in data and "ft" in data:
            self.uv = UVLayout(coords=np.asarray(data["vt"], np.float32), faces=np.asarray(data["ft"], np.int64))
        else:
            layout = _cylindrical_uv(self.v_template.cpu().numpy())
            self.uv = UVLayout(coords=layout.coords, faces=self.faces)

    @property
    def dtype(self):
        return self.v_template.dtype

    def default_shape(self, batch: int = 1) -> torch.Tensor:
        return torch.zeros(batch, len(self.shape_names), dtype=self.dtype)

    def forward(self, shape, pose, transl=None) -> BodyOutput:
        from smplx.lbs import batch_rigid_transform, batch_rodrigues, blend_shapes, vertices2joints

        batch = max(shape.shape[0], pose.shape[0])
        shape = shape.to(self.dtype).expand(batch, -1)
        pose = pose.to(self.dtype).expand(batch, -1, -1)
        full_pose = torch.cat(
            [pose, pose.new_zeros(batch, self.num_model_joints - pose.shape[1], 3)], dim=1
        )
        v_shaped = self.v_template + blend_shapes(shape, self.shapedirs)
        rest_joints = vertices2joints(self.J_regressor, v_shaped)
        rotations = batch_rodrigues(full_pose.reshape(-1, 3)).reshape(batch, -1, 3, 3)
        eye = torch.eye(3, dtype=self.dtype)
        pose_feature = (rotations[:, 1:] - eye).reshape(batch, -1)
        v_rest = v_shaped + (pose_feature @ self.posedirs).reshape(batch, -1, 3)
        posed_joints, joint_transforms = batch_rigid_transform(rotations, rest_joints, self.parents, dtype=self.dtype)
        blend = torch.einsum("vj,bjik->bvik", self.lbs_weights, joint_transforms[..., :3, :])
        if transl is not None:
            offset = transl.to(self.dtype).expand(batch, 3)
            blend = torch.cat([blend[..., :3], blend[..., 3:] + offset[:, None, :, None]], dim=-1)
            posed_joints = posed_joints + offset[:, None, :]
        # The maps act on the shaped template; pose-corrective offsets are added on the body only.
        vertices = (blend[..., :3] @ v_rest[..., None])[..., 0] + blend[..., 3]
        return BodyOutput(vertices=vertices, joints=posed_joints[:, : len(FITTING_JOINTS)], transforms=blend)

    def rig(self, shape, poses, transl=None) -> Rig:
        """The model's own joints, bound in the T-pose with the first pose's corrective offsets in the bind
        vertices (a skin cannot carry pose-dependent offsets: this makes the first pose exact)."""
        from smplx.lbs import batch_rigid_transform, batch_rodrigues, blend_shapes, vertices2joints

        with torch.no_grad():
            shape, poses = shape.to(self.dtype)[:1], poses.to(self.dtype)
            count = poses.shape[0]
            full = torch.cat([poses, poses.new_zeros(count, self.num_model_joints - poses.shape[1], 3)], dim=1)
            v_shaped = self.v_template + blend_shapes(shape, self.shapedirs)
            rest_joints = vertices2joints(self.J_regressor, v_shaped)  # (1, N, 3)
            rotations = batch_rodrigues(full.reshape(-1, 3)).reshape(count, -1, 3, 3)
            posed_joints, _ = batch_rigid_transform(rotations, rest_joints.expand(count, -1, -1), self.parents,
                                                    dtype=self.dtype)
            # World rotations down the chain; the translations are the posed joints.
            world = torch.zeros(count, self.num_model_joints, 4, 4, dtype=self.dtype)
            world[..., 3, 3] = 1.0
            chain = [rotations[:, 0]]
            for j in range(1, self.num_model_joints):
                chain.append(chain[int(self.parents[j])] @ rotations[:, j])
            world[..., :3, :3] = torch.stack(chain, 1)
            world[..., :3, 3] = posed_joints + (0 if transl is None else transl.to(self.dtype).reshape(1, 1, 3))
            bind = torch.eye(4, dtype=self.dtype).repeat(self.num_model_joints, 1, 1)
            bind[:, :3, 3] = rest_joints[0]
            pose_feature = (rotations[:1, 1:] - torch.eye(3, dtype=self.dtype)).reshape(1, -1)
            bind_vertices = v_shaped[0] + (pose_feature @ self.posedirs).reshape(-1, 3)
            parents = [-1] + [int(p) for p in self.parents[1:]]
            return Rig(list(self.joint_names_all), parents, bind.double().numpy(), world.double().numpy(),
                       self.lbs_weights.double().numpy(), bind_vertices.double().numpy())
