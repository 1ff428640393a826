"""The fit's inputs checked and brought into the fitting's terms: the scan as a standing person, named
joints in the canonical frame, a pedestal or floor under the feet left out."""
import json

import numpy as np
import torch

from ..body import FITTING_JOINTS, JOINT_INDEX
from ..errors import InputError
from ..geometry.transforms import apply_transform
from .support import support_top

MIN_HEIGHT, MAX_HEIGHT = 0.9, 2.6  # metres: what can be fitted as a standing person
SUPPORT_GAP = 0.01  # metres above a support's top that are left out with it (its top surface's noise)


def check_person(scan) -> None:
    """A one-line error unless the scan, as read, is as tall as a standing person."""
    height = float(np.ptp(scan.points[:, 1]))
    if not MIN_HEIGHT <= height <= MAX_HEIGHT:
        raise InputError(
            f"{scan.source}: {height:.2f} m tall after unit detection; "
            f"a standing person is {MIN_HEIGHT}-{MAX_HEIGHT} m (a partial scan, or wrong --units/--up?)"
        )


def check_recipe_labels(scan, recipe) -> None:
    """A one-line error, before any fitting, where an unlabelled scan meets a recipe that chooses garments
    without segmenting the scan first."""
    if scan.labels is not None:
        return
    kinds = [stage.kind for stage in recipe.stages]
    if "choose" in kinds and "segment" not in kinds[: kinds.index("choose")]:
        choose = recipe.stages[kinds.index("choose")]
        raise InputError(f"the scan has no labels and the recipe segments it in no stage before '{choose.name}': "
                         "add a segment stage or pass --labels")


def read_joints(path: str) -> dict:
    """Named 3D joints from a JSON file {"left_knee": [x, y, z], ...} in the scan file's frame."""
    try:
        with open(path) as handle:
            data = json.load(handle)
    except (OSError, json.JSONDecodeError) as error:
        raise InputError(f"cannot read joints file {path}: {error}")
    data = data.get("joints", data) if isinstance(data, dict) else data
    unknown = [k for k in data if k not in FITTING_JOINTS]
    if unknown:
        raise InputError(f"{path}: unknown joint name(s) {', '.join(unknown[:4])}; known: {', '.join(FITTING_JOINTS)}")
    try:
        return {k: np.asarray(v, float).reshape(3) for k, v in data.items()}
    except ValueError:
        raise InputError(f"{path}: each joint must be [x, y, z]")


def joint_targets(body, joints, scan):
    """(mask (J,), positions (J, 3) canonical frame) for the body's joints term from named joints in the scan
    file's frame (a dict, or the path of a JSON file); None without joints."""
    if not joints:
        return None
    named = read_joints(joints) if isinstance(joints, str) else joints
    to_canonical = np.linalg.inv(scan.to_source)
    mask = torch.zeros(len(body.joint_names), dtype=torch.bool)
    positions = torch.zeros(len(body.joint_names), 3, dtype=body.dtype)
    for name, xyz in named.items():
        mask[JOINT_INDEX[name]] = True
        positions[JOINT_INDEX[name]] = torch.as_tensor(apply_transform(to_canonical, np.asarray(xyz)), dtype=body.dtype)
    return mask, positions


def without_support(scan, target, notes):
    """The target without a pedestal or floor patch under the person, and which scan vertices were on it."""
    top = support_top(target.points)
    if top is None:
        return target, None
    keep = target.points[:, 1] >= top + SUPPORT_GAP
    support = scan.points[:, 1] < top + SUPPORT_GAP
    height = top - float(target.points[:, 1].min())
    notes.append(f"a support under the person (pedestal or floor, {height:.2f} m tall, {int(support.sum())} vertices) "
                 "was left out of the fit; its vertices are labelled 255 in labels.npy")
    return target.subset(keep), support
