"""Named body poses and the pose file (docs/poses.md): what `smplicit-fit repose --pose` accepts.

A pose is (1, J, 3) axis-angle rotations in radians, one per fitting joint (FITTING_JOINTS order), relative to
the T-pose and in the canonical frame (y up, facing +z, x to the body's left), as `BodyModel.forward` takes it.
A pose file names some joints' rotations; the others keep their base pose's (the T-pose unless it says).
"""
import json
import math
from importlib.resources import files
from pathlib import Path

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ..errors import InputError
from .joints import FITTING_JOINTS

POSE_FORMAT = "smplicit-fit pose"
POSE_VERSION = 1
# Name -> the BodyModel.pose_preset kind it is.
PRESET_POSES = {"a-pose": "a_pose", "t-pose": "t_pose"}
# Names shipped as pose files, smplicit_fit/poses/<name>.json, written in the format users write.
SHIPPED_POSES = ("walk", "sit", "stand", "wave")
POSE_NAMES = (*PRESET_POSES, *SHIPPED_POSES)
SHIPPED_POSE_DIR = files("smplicit_fit") / "poses"

UNITS = {"radians": 1.0, "degrees": math.pi / 180.0}
AXIS_ANGLE = "axis-angle"
EULER_PREFIX = "euler-"  # then a scipy Rotation.from_euler sequence: "XYZ" intrinsic, "xyz" extrinsic
FILE_KEYS = ("format", "version", "description", "units", "rotation", "base", "joints")


def load_pose(spec: str, body, shape: torch.Tensor) -> torch.Tensor:
    """The pose (1, J, 3) (radians, canonical frame, relative to the T-pose) of a pose name or a pose file.

    spec: one of POSE_NAMES ('a-pose', 't-pose', 'walk', ...) or the path of a JSON pose file (docs/poses.md).
    body: the BodyModel the pose is for (its presets, joints and dtype); shape: its shape (B, S), of which the
    first row sets the presets (they may depend on it) and the result's dtype and device.
    Raises InputError, with a one-line message, for an unknown name or a bad file.
    """
    return _load_pose(spec, body, shape[:1], chain=())


def pose_from_record(record, body, shape: torch.Tensor, source: str = "pose") -> torch.Tensor:
    """The pose (1, J, 3) of a pose-file dict (json.load of a pose file); `source` names it in error messages."""
    return _pose_from_record(record, body, shape[:1], source, chain=())


def pose_record(pose: torch.Tensor) -> dict:
    """A pose (1, J, 3) (radians, FITTING_JOINTS order) as a pose-file dict naming every joint, in radians
    as axis-angles: json.dump of it is a pose file that `load_pose` reads back to the same tensor."""
    if pose.ndim != 3 or pose.shape[0] != 1 or pose.shape[1:] != (len(FITTING_JOINTS), 3):
        raise ValueError(f"expected a pose of shape (1, {len(FITTING_JOINTS)}, 3), got {tuple(pose.shape)}")
    values = pose.detach().cpu().double()[0]
    if not torch.isfinite(values).all():
        raise ValueError("the pose has non-finite values; a pose file cannot hold them")
    return {
        "format": POSE_FORMAT,
        "version": POSE_VERSION,
        "units": "radians",
        "rotation": AXIS_ANGLE,
        "joints": {name: [float(x) for x in values[j]] for j, name in enumerate(FITTING_JOINTS)},
    }


def save_pose(path, pose: torch.Tensor) -> None:
    """Write a pose (1, J, 3) as a JSON pose file (`pose_record`), one joint a line."""
    record = pose_record(pose)
    joints = record.pop("joints")
    head = "".join(f"  {json.dumps(key)}: {json.dumps(value)},\n" for key, value in record.items())
    lines = ",\n".join(f"    {json.dumps(name)}: {json.dumps(vector)}" for name, vector in joints.items())
    Path(path).write_text(f'{{\n{head}  "joints": {{\n{lines}\n  }}\n}}\n')


# --- internals ----------------------------------------------------------------------------------------------
def _names_hint() -> str:
    return f"use one of {', '.join(POSE_NAMES)} or the path of a .json pose file"


def _looks_like_path(spec: str) -> bool:
    return spec.lower().endswith(".json") or "/" in spec or "\\" in spec or Path(spec).exists()


def _load_pose(spec, body, shape, chain):
    name = str(spec).strip().lower().replace("_", "-")
    if name in chain:
        raise InputError(f"pose {name!r} is its own base ({' -> '.join((*chain, name))})")
    if name in PRESET_POSES:
        return body.pose_preset(PRESET_POSES[name], shape).to(shape)
    if name in SHIPPED_POSES:
        resource = SHIPPED_POSE_DIR / f"{name}.json"
        return _pose_from_text(resource.read_text(), body, shape, f"shipped pose {name!r}", (*chain, name))
    if _looks_like_path(str(spec)):
        return _pose_from_file(Path(spec), body, shape, chain)
    raise InputError(f"unknown pose {spec!r}; {_names_hint()}")


def _pose_from_file(path, body, shape, chain):
    if not path.exists():
        raise InputError(f"pose file {path} not found; {_names_hint()}")
    if not path.is_file():
        raise InputError(f"pose file {path} is not a file; {_names_hint()}")
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise InputError(f"pose file {path} is not JSON (not even text); see docs/poses.md") from None
    return _pose_from_text(text, body, shape, f"pose file {path}", chain)


def _pose_from_text(text, body, shape, source, chain):
    try:
        record = json.loads(text)
    except json.JSONDecodeError as error:
        raise InputError(f"{source} is not JSON ({error}); see docs/poses.md") from None
    return _pose_from_record(record, body, shape, source, chain)


def _pose_from_record(record, body, shape, source, chain):
    if not isinstance(record, dict):
        raise InputError(f"{source}: expected a JSON object with \"format\": \"{POSE_FORMAT}\", "
                         f"got {type(record).__name__}; see docs/poses.md")
    if record.get("format") != POSE_FORMAT:
        raise InputError(f"{source} is not a pose file: \"format\" is {json.dumps(record.get('format'))}, "
                         f"expected \"{POSE_FORMAT}\"; see docs/poses.md")
    if type(record.get("version")) is not int or record.get("version") != POSE_VERSION:
        raise InputError(f"{source}: pose-file version {json.dumps(record.get('version'))} is not one this "
                         f"smplicit-fit reads (it reads version {POSE_VERSION})")
    unknown = [key for key in record if key not in FILE_KEYS]
    if unknown:
        raise InputError(f"{source}: unknown key(s) {', '.join(map(repr, unknown))}; "
                         f"a pose file has {', '.join(FILE_KEYS)}")
    units = record.get("units")
    if units not in UNITS:
        raise InputError(f"{source}: \"units\" must be \"radians\" or \"degrees\", got {json.dumps(units)}")
    to_rotvec = _rotation_reader(record.get("rotation", AXIS_ANGLE), source)
    joints = record.get("joints", {})
    if not isinstance(joints, dict):
        raise InputError(f"{source}: \"joints\" must be an object of joint name -> [x, y, z]")

    base = record.get("base", "t-pose")
    if not isinstance(base, str) or base.strip().lower().replace("_", "-") not in POSE_NAMES:
        raise InputError(f"{source}: unknown base pose {json.dumps(base)}; bases are {', '.join(POSE_NAMES)}")
    pose = _load_pose(base, body, shape, chain).clone()
    joint_index = {name: j for j, name in enumerate(body.joint_names)}
    for name, vector in joints.items():
        if name not in joint_index:
            raise InputError(f"{source}: unknown joint {name!r}; joints are {', '.join(body.joint_names)}")
        if (not isinstance(vector, list) or len(vector) != 3
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in vector)):
            raise InputError(f"{source}: joint {name!r} needs 3 numbers [x, y, z], got {json.dumps(vector)[:60]}")
        values = np.array(vector, dtype=np.float64)
        if not np.isfinite(values).all():
            raise InputError(f"{source}: joint {name!r} has a non-finite value {json.dumps(vector)}")
        pose[0, joint_index[name]] = torch.as_tensor(to_rotvec(values * UNITS[units]), dtype=pose.dtype)
    return pose


def _rotation_reader(rotation, source):
    """(3,) angles in radians -> (3,) axis-angle vector, for the file's "rotation" kind."""
    if rotation == AXIS_ANGLE:
        return lambda values: values
    hint = f"\"rotation\" must be \"{AXIS_ANGLE}\" or \"{EULER_PREFIX}\" and three axes, e.g. \"euler-XYZ\""
    if not isinstance(rotation, str) or not rotation.startswith(EULER_PREFIX):
        raise InputError(f"{source}: {hint}, got {json.dumps(rotation)}")
    sequence = rotation[len(EULER_PREFIX):]
    try:
        Rotation.from_euler(sequence, [0.0, 0.0, 0.0])  # scipy's check of the sequence: 3 axes, one case
    except ValueError:
        raise InputError(f"{source}: {hint} (all upper case: about the turning axes, all lower case: about "
                         f"the fixed axes), got {json.dumps(rotation)}") from None
    return lambda values: Rotation.from_euler(sequence, values).as_rotvec()
