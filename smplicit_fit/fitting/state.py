"""The fitted parameters: body shape, pose, translation, and one latent code per garment, as leaf tensors
that stages free or freeze by name ('orientation', 'translation', 'shape', 'pose', 'z')."""
from dataclasses import dataclass, field

import numpy as np
import torch


def raw_shape(shape: torch.Tensor, bounded: bool) -> torch.Tensor:
    """The optimised form of a shape (1, S): logits of values kept inside [0.02, 0.98] where the shape is
    bounded, else the shape itself (a copy)."""
    return torch.logit(shape.clamp(0.02, 0.98)) if bounded else shape.clone()


@dataclass
class FitState:
    """The parameters a fit optimises, canonical frame (metres, y up, facing +z), batch of one.

    The body's vertices are `body.forward(shape(), pose(), translation)`. Shapes with bounded phenotypes
    (Anny's six, in [0, 1]) are optimised as logits, so that no step leaves their range.
    """

    body: object
    shape_raw: torch.Tensor  # (1, S): logits of phenotypes in [0, 1] (Anny) or betas as they are
    orientation: torch.Tensor  # (1, 3) global rotation (the pelvis joint), axis-angle
    body_pose: torch.Tensor  # (1, J - 1, 3) other joints, relative to the T-pose
    translation: torch.Tensor  # (1, 3)
    codes: dict = field(default_factory=dict)  # class -> (1, Z)
    bounded: bool = True

    @classmethod
    def start(cls, body, shape=None, pose=None, translation=None) -> "FitState":
        """The body's default shape in its rest pose at the origin, or the values given."""
        bounded = body.bounded_shape
        shape = body.default_shape() if shape is None else torch.as_tensor(shape, dtype=body.dtype).reshape(1, -1)
        raw = raw_shape(shape, bounded)
        pose = (body.pose_preset("rest", shape) if pose is None
                else torch.as_tensor(pose, dtype=body.dtype).reshape(1, -1, 3))
        translation = (torch.zeros(1, 3, dtype=body.dtype) if translation is None
                       else torch.as_tensor(translation, dtype=body.dtype).reshape(1, 3))
        return cls(body, raw.clone(), pose[:, :1].clone(), pose[:, 1:].clone(), translation.clone(), {}, bounded)

    def place(self, shape, pose, orientation, translation) -> None:
        """Take a placement's values in place: shape (S,), pose (J, 3), orientation (3,), translation (3,)."""
        dtype = self.body.dtype
        with torch.no_grad():
            shape = torch.as_tensor(shape, dtype=dtype)[None]
            self.shape_raw.copy_(raw_shape(shape, self.bounded))
            self.body_pose.copy_(torch.as_tensor(pose, dtype=dtype)[None, 1:])
            self.orientation.copy_(torch.as_tensor(orientation, dtype=dtype)[None])
            self.translation.copy_(torch.as_tensor(translation, dtype=dtype)[None])

    def shape(self) -> torch.Tensor:
        return torch.sigmoid(self.shape_raw) if self.bounded else self.shape_raw

    def pose(self) -> torch.Tensor:
        return torch.cat([self.orientation, self.body_pose], dim=1)

    # Learning-rate factors per group, relative to a stage's lr: radians, logits and latent units move
    # freely; translation in metres more slowly.
    LR_FACTOR = {"orientation": 1.0, "translation": 0.25, "shape": 2.0, "pose": 1.0, "z": 1.0}

    def param_groups(self, names, lr: float) -> list:
        """Optimiser parameter groups for the named parameters, with their learning-rate factors."""
        return [{"params": self.groups([name]), "lr": lr * self.LR_FACTOR[name], "factor": self.LR_FACTOR[name]}
                for name in names if self.groups([name])]

    def groups(self, names) -> list:
        """The leaf tensors of the named parameter groups."""
        tensors = []
        for name in names:
            if name == "orientation":
                tensors.append(self.orientation)
            elif name == "translation":
                tensors.append(self.translation)
            elif name == "shape":
                tensors.append(self.shape_raw)
            elif name == "pose":
                tensors.append(self.body_pose)
            elif name == "z":
                tensors.extend(self.codes.values())
        return tensors

    def free(self, names) -> list:
        for tensor in self.groups(("orientation", "translation", "shape", "pose", "z")):
            tensor.requires_grad_(False)
        tensors = self.groups(names)
        for tensor in tensors:
            tensor.requires_grad_(True)
        return tensors

    def body_output(self):
        return self.body.forward(self.shape(), self.pose(), self.translation)

    def copy(self) -> "FitState":
        return FitState(self.body, self.shape_raw.detach().clone(), self.orientation.detach().clone(),
                        self.body_pose.detach().clone(), self.translation.detach().clone(),
                        {c: z.detach().clone() for c, z in self.codes.items()}, self.bounded)

    def restore(self, other: "FitState") -> None:
        """Take another state's values in place (the tensors stay the same objects)."""
        with torch.no_grad():
            self.shape_raw.copy_(other.shape_raw)
            self.orientation.copy_(other.orientation)
            self.body_pose.copy_(other.body_pose)
            self.translation.copy_(other.translation)
            for c, z in other.codes.items():
                self.codes[c].copy_(z)

    def set_codes(self, codes: dict) -> None:
        self.codes = {c: torch.as_tensor(np.asarray(z, np.float32)).reshape(1, -1).clone() for c, z in codes.items()}
