"""Segmenting an unlabelled scan into skin and garment classes, from a body fitted inside it.

A scan point is skin where it lies on the body; otherwise it belongs to the garment class of the body part
it covers (trunk and arms: upper; legs: pants, or skirt where cloth bridges between the legs; feet:
shoes; top and back of the head: hair). Where the scan has colours, points coloured like the confidently
bare points are counted as skin too. Garment models refine this afterwards (`relabel_by_models`).
"""
import numpy as np
import torch
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX, PART_INDEX, PART_NAMES
from ..garment_classes import LABELS
from ..garments.precision import network_precision
from .losses import vertex_normals

SKIN_OFFSET = 0.007  # metres: points closer to the fitted body than this are taken as skin
PART_CLASS = {
    "torso": "upper", "neck": "upper", "upperarm_l": "upper", "upperarm_r": "upper", "lowerarm_l": "upper",
    "lowerarm_r": "upper", "upperleg_l": "pants", "upperleg_r": "pants", "lowerleg_l": "pants", "lowerleg_r": "pants",
    "foot_l": "shoes", "foot_r": "shoes", "head": "hair", "hand_l": "skin", "hand_r": "skin",
}


def body_offsets(body, state, points: np.ndarray):
    """Signed offset (N,) of points outside the fitted body (point-to-plane at the nearest vertex) and the
    body part (N,) of that vertex."""
    with torch.no_grad():
        vertices = state.body_output().vertices[0]
        normals = vertex_normals(vertices, torch.as_tensor(body.faces)).numpy()
    vertices = vertices.numpy()
    _, nearest = cKDTree(vertices).query(points, workers=-1)
    offset = ((points - vertices[nearest]) * normals[nearest]).sum(1)
    return offset, body.part_labels[nearest]


def bridges_between_legs(body, state, points: np.ndarray, labels: np.ndarray) -> bool:
    """Whether cloth spans the gap between the thighs below the crotch (a skirt, not pants)."""
    with torch.no_grad():
        canonical = body.unpose_points(torch.as_tensor(points, dtype=body.dtype)[None], state.shape(), state.pose(),
                                       state.translation, kind="a_star")[0].numpy()
        joints = body.canonical_output(state.shape(), "a_star").joints[0].numpy()
    hip_y = joints[JOINT_INDEX["left_hip"], 1]
    knee_y = joints[JOINT_INDEX["left_knee"], 1]
    legs = labels == LABELS["pants"]
    # In front of or behind the thighs, not in the gap between them, where loose trouser legs also reach.
    off_the_legs = np.abs(canonical[:, 2] - joints[JOINT_INDEX["left_hip"], 2]) > 0.06
    between = legs & off_the_legs & (np.abs(canonical[:, 0]) < 0.035) & (canonical[:, 1] < hip_y - 0.15) & (canonical[:, 1] > knee_y)
    # A skirt's panels cover about a twentieth of its surface there; loose trouser fronts a few points.
    return int(between.sum()) > max(30, 0.03 * int(legs.sum()))


def segment_scan(body, state, target, colors=None):
    """Labels (N,) for the target's points and notes on what was decided."""
    offset, parts = body_offsets(body, state, target.points)
    part_class = np.array([LABELS[PART_CLASS[name]] for name in PART_NAMES], dtype=np.uint8)[parts]
    labels = np.where(offset < SKIN_OFFSET, LABELS["skin"], part_class).astype(np.uint8)
    notes = []
    if colors is not None:
        labels = _skin_by_colour(labels, colors, offset)
        notes.append("used scan colours to tell skin from cloth")
    if bridges_between_legs(body, state, target.points, labels):
        labels[labels == LABELS["pants"]] = LABELS["skirt"]
        notes.append("cloth bridges the legs: lower garment taken as a skirt")
    # The face stays bare: hair is only what covers the top and back of the head.
    face = (parts == PART_INDEX["head"]) & (labels == LABELS["hair"]) & _is_face(body, state, target.points)
    labels[face] = LABELS["skin"]
    return labels, notes


def _is_face(body, state, points):
    with torch.no_grad():
        canonical = body.unpose_points(torch.as_tensor(points, dtype=body.dtype)[None], state.shape(), state.pose(),
                                       state.translation, kind="t_pose")[0].numpy()
        joints = body.canonical_output(state.shape(), "t_pose").joints[0].numpy()
    head = joints[JOINT_INDEX["head"]]
    return (canonical[:, 2] > head[2] + 0.02) & (canonical[:, 1] < head[1] + 0.09)


def _skin_by_colour(labels, colors, offset):
    """Points whose colour is close to the colour of confidently bare points become skin."""
    colors = np.asarray(colors, np.float64)
    bare = (labels == LABELS["skin"]) & (offset < 0.003)
    if bare.sum() < 50:
        return labels
    reference = np.median(colors[bare], axis=0)
    spread = np.median(np.linalg.norm(colors[bare] - reference, axis=1)) + 8.0
    close = np.linalg.norm(colors - reference, axis=1) < 2.0 * spread
    out = labels.copy()
    out[close & (offset < 0.02)] = LABELS["skin"]
    return out


def relabel_by_models(body, state, target, labels, models, margin=0.004):
    """Where a garment model places its surface on a point, and the body does not, the point is that
    garment's: the classes whose model explains a point best win ("which model explains a point best")."""
    offset, _ = body_offsets(body, state, target.points)
    best_class = np.full(len(labels), 255, np.uint8)
    best_value = np.full(len(labels), np.inf)
    with torch.no_grad():
        shape, pose = state.shape(), state.pose()
        points = torch.as_tensor(target.points, dtype=body.dtype)[None]
        for cls, model in models.items():
            unposed = body.unpose_points(points, shape, pose, state.translation, kind=model.pose_kind).float()
            with network_precision():
                values = model.garment_udf(unposed, body, shape.float(), state.codes[cls])[0].float().numpy()
            # Outside its class's box a model was never trained: its values there say nothing.
            lo, hi = model.box(body, shape.float())
            values[~np.all((unposed[0].numpy() > lo) & (unposed[0].numpy() < hi), axis=1)] = np.inf
            better = values < best_value
            best_value[better] = values[better]
            best_class[better] = LABELS[cls]
    out = labels.copy()
    explained = (best_value < model_threshold(models) + margin) & (offset > SKIN_OFFSET * 0.6)
    out[explained] = best_class[explained]
    return out


def model_threshold(models):
    return max(m.threshold for m in models.values())
