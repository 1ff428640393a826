"""Body models behind one interface: Anny (default, shipped) and SMPL/SMPL-X from a user's own file."""
import functools

from ..errors import InputError
from .base import A_STAR_HIP_ANGLE, POSE_KINDS, BodyModel, BodyOutput, UVLayout
from .joints import FITTING_JOINTS, FITTING_PARENTS, JOINT_INDEX
from .occlusion_map import occlusion_map
from .parts import PART_INDEX, PART_NAMES

__all__ = [
    "A_STAR_HIP_ANGLE",
    "POSE_KINDS",
    "BodyModel",
    "BodyOutput",
    "UVLayout",
    "FITTING_JOINTS",
    "FITTING_PARENTS",
    "JOINT_INDEX",
    "PART_INDEX",
    "PART_NAMES",
    "load_body_model",
    "occlusion_map",
]


@functools.lru_cache(maxsize=4)
def load_body_model(spec: str = "anny") -> BodyModel:
    """A body model from a spec: 'anny' (default), 'smpl:/path/model.pkl|.npz' or 'smplx:/path/model.npz'.

    Loaded models are shared within a process (loading Anny takes a second or two).
    """
    if spec in ("anny", "", None):
        from .anny_body import AnnyBody

        return AnnyBody()
    kind, _, path = spec.partition(":")
    if kind in ("smpl", "smplx") and path:
        from .smpl_body import SMPLBody

        return SMPLBody(path, kind=kind)
    raise InputError(
        f"unknown body model {spec!r}: use 'anny', 'smpl:/path/to/model.pkl' or 'smplx:/path/to/model.npz'"
    )
