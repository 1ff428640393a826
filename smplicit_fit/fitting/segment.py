"""Segmenting an unlabelled scan into skin and garment classes by rules on a body fitted inside it: a segment
stage's `method = "rules"` (the default is the learnt network, `segmentation`).

A scan point is skin where it lies on the body; otherwise it belongs to the garment class of the body part
it covers (trunk and arms: upper; legs: the lower garment; feet: shoes; top and back of the head: hair).
Where the scan has colours, points coloured like the confidently bare points are counted as skin too.
Feet are shoes only where the scan lies clearly outside them as a whole (`bare_feet`). Whether the lower
garment is pants or a skirt, the two garment models decide (`lower_garment_by_models`); after the garment
fit, the models refine the labels (`relabel_by_models`), except on a forearm that showed no sleeve before,
and a patch of skin that one garment encloses becomes that garment (`fill_enclosed_skin`). How much of a
fitted garment the labels show as cloth (`clothed_share`) decides whether a self-found one is kept. Long hair
over the back, which the body parts give to the top, goes to the hair where it lies outside the top's
surface (`long_hair_by_models`). The recipe's segment, hair and relabel stages call these.
"""
import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX, PART_INDEX, PART_NAMES
from ..garment_classes import IGNORE_LABEL, LABELS
from ..garments.model import model_for
from ..garments.precision import network_precision
from ..garments.reconstruct import fit_code
from ..geometry.normals import vertex_normals
from .target import GarmentSamples

SKIN_OFFSET = 0.007  # metres: points closer to the fitted body than this are taken as skin
# metres: feet whose scan points lie a median of less than this outside the fitted feet are bare. A shoe
# adds its sole and upper over most of the foot; a bare foot, fitted well or badly, scatters around zero.
SHOE_MIN_OFFSET = 0.005
# A forearm with fewer of its points than this labelled upper before the garment fit is bare: the upper
# model's surface may not claim it afterwards. Sleeves end above the elbow or near the wrist; a fitted
# sleeve that reaches the wrist over a bare forearm is the model's guess, not the scan's.
SLEEVE_MIN_SHARE = 0.4
# A patch of skin labels is a garment's if at least this share of the labels around it are that garment's,
# it reaches no body end and its edge is one ring: clothes have no holes but their openings, and every
# opening leads to an end or to another garment. A band round the body (a bare midriff between a top and
# trousers whose waist was taken for the top) has two rings.
ENCLOSED_SHARE = 0.9
# Or half of them, if that garment is the one of the body part under the patch: tight trousers on the thighs
# taken for skin are bordered by the trousers below and the top's hem above.
ENCLOSED_PART_SHARE = 0.5
CLOTHED_REACH = 0.03  # metres: a garment vertex farther than this from every scan point is not seen
# Long hair over the back is labelled as the top by body part. Fitted without the back behind and below the
# neck (to `drop` under the neck joint), the top's model puts its back where the rest of the top and its
# prior place it; scan points there more than `margin` outside that surface are hair (`long_hair_by_models`;
# the defaults are the hair stage's).
BODY_ENDS = ("head", "hand_l", "hand_r", "foot_l", "foot_r")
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


def garment_of_part(parts: np.ndarray) -> np.ndarray:
    """The label (N,) of the garment class that covers each body part index (PART_CLASS)."""
    return np.array([LABELS[PART_CLASS[name]] for name in PART_NAMES], dtype=np.uint8)[parts]


def segment_scan(body, state, target, colors=None):
    """Labels (N,) for the target's points and notes on what was decided."""
    offset, parts = body_offsets(body, state, target.points)
    part_class = garment_of_part(parts)
    labels = np.where(offset < SKIN_OFFSET, LABELS["skin"], part_class).astype(np.uint8)
    labels, notes = bare_feet(labels, part_class == LABELS["shoes"], offset)
    if colors is not None:
        labels = _skin_by_colour(labels, colors, offset)
        notes.append("used scan colours to tell skin from cloth")
    # The face stays bare: hair is only what covers the top and back of the head.
    face = (parts == PART_INDEX["head"]) & (labels == LABELS["hair"]) & _is_face(body, state, target.points)
    labels[face] = LABELS["skin"]
    return labels, notes


def bare_feet(labels, feet, offset):
    """Labels with the feet (a mask) made skin where their points lie too close to the fitted feet, as a
    whole, for shoes; with a note when that was so. Taken one point at a time, a third of the points of a
    loosely fitted bare foot can lie beyond SKIN_OFFSET."""
    median = np.median(offset[feet]) if feet.any() else np.inf
    if median >= SHOE_MIN_OFFSET:
        return labels, []
    out = labels.copy()
    out[feet & (labels == LABELS["shoes"])] = LABELS["skin"]
    return out, [f"feet taken as bare: the scan lies a median {1000 * median:.1f} mm outside the fitted feet "
                 f"(shoes: over {1000 * SHOE_MIN_OFFSET:.0f} mm)"]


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


def relabel_by_models(body, state, target, labels, models, margin=0.006):
    """Where a garment model places its surface on a point, the point is that garment's: the class whose
    model explains a point best wins ("which model explains a point best"). Points on the fitted body count
    too: a tight top lies within SKIN_OFFSET of a body fitted on it, and only the garment model tells it
    from skin. A forearm that had no sleeve before stays bare (`bare_forearms`). Skin patches a garment
    encloses then become that garment (`fill_enclosed_skin`)."""
    offset, parts = body_offsets(body, state, target.points)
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
    explained = (best_value < model_threshold(models) + margin) & (offset > -SKIN_OFFSET)
    out[explained] = best_class[explained]
    out = bare_forearms(out, labels, parts)
    return fill_enclosed_skin(out, target.points, parts)


def fill_enclosed_skin(labels, points, parts, neighbours=8, reach=0.02):
    """Labels with every patch of skin that one garment encloses given to that garment (ENCLOSED_SHARE), or
    that garments enclose, half of them the garment of its body part, given to that one (ENCLOSED_PART_SHARE).

    Where a tight top or tight trousers lie on a body fitted a little too large, their points fall inside
    the body and look like skin, in patches the garment surrounds. Bare skin always reaches a body end
    (the neckline the face, a bare arm the hand) or lies between two garment edges (a midriff). Patches are
    the connected pieces of the skin points' neighbour graph (`neighbours` nearest points within `reach`)."""
    rows, cols = _neighbour_pairs(points, neighbours, reach)
    skin = labels == LABELS["skin"]
    patch = np.where(skin, _components(len(points), rows, cols, skin[rows] & skin[cols]), -1)
    ends = np.unique(patch[skin & np.isin(parts, [PART_INDEX[name] for name in BODY_ENDS])])
    rim = skin[rows] & ~skin[cols]
    rim_patch, rim_point = patch[rows[rim]], cols[rim]
    part_class = garment_of_part(parts)
    out = labels.copy()
    for index in np.setdiff1d(np.unique(rim_patch), ends):
        edge = rim_point[rim_patch == index]
        inside = patch == index
        values, counts = np.unique(labels[edge], return_counts=True)
        own = np.bincount(part_class[inside]).argmax()  # the garment of the body part under the patch
        if counts.max() >= ENCLOSED_SHARE * counts.sum():
            garment = values[counts.argmax()]
        elif np.sum(counts[values == own]) >= ENCLOSED_PART_SHARE * counts.sum():
            garment = own
        else:
            continue
        if _ring_count(points[np.unique(edge)]) == 1:
            out[inside] = garment
    return out


def _neighbour_pairs(points, neighbours, reach):
    """(rows, cols): each point and its `neighbours` nearest points closer than `reach`."""
    distance, nearest = cKDTree(points).query(points, min(neighbours + 1, len(points)), workers=-1)
    rows = np.repeat(np.arange(len(points)), nearest.shape[1] - 1)
    close = distance[:, 1:].ravel() < reach
    return rows[close], nearest[:, 1:].ravel()[close]


def _components(count, rows, cols, keep):
    return trimesh.graph.connected_component_labels(np.stack([rows[keep], cols[keep]], 1), node_count=count)


def _ring_count(edge_points, reach=0.03, min_share=0.1):
    """How many separate rings the points along a patch's edge form (pieces with >= min_share of them)."""
    if len(edge_points) < 4:
        return 1
    rows, cols = _neighbour_pairs(edge_points, 8, reach)
    sizes = np.bincount(_components(len(edge_points), rows, cols, np.ones(len(rows), bool)))
    return int(np.sum(sizes >= min_share * len(edge_points)))


def bare_forearms(labels, before, parts):
    """Labels with each forearm made skin where its labels `before` the garment fit show no sleeve on it."""
    out = labels.copy()
    for name in ("lowerarm_l", "lowerarm_r"):
        forearm = parts == PART_INDEX[name]
        if forearm.any() and np.mean(before[forearm] == LABELS["upper"]) < SLEEVE_MIN_SHARE:
            out[forearm & (out == LABELS["upper"])] = LABELS["skin"]
    return out


def lower_garment_by_models(body, state, target, labels, rng, iterations=40, limit=3000, models=None):
    """Pants or a skirt: the class whose model, its code briefly fitted (paper Eq. 5 with z free), explains
    the scan's lower-garment points and the free space around them best. Shorts and mini skirts, flared
    skirts and wide trousers are alike in where they cover the body; only their shapes tell them apart.

    Returns the labels with every lower-garment point given that class, and {class: median error in mm}."""
    lower = np.isin(labels, [LABELS["pants"], LABELS["skirt"]])
    if lower.sum() < 200:
        return labels, {}
    errors = {}
    with torch.no_grad():
        shape, pose = state.shape(), state.pose()
    for cls in ("pants", "skirt"):
        model = model_for(cls, body, models)
        relabelled = labels.copy()
        relabelled[lower] = LABELS[cls]
        samples = GarmentSamples(target.with_labels(relabelled), cls, rng, 1.0, limit=limit)
        points, distances = samples.canonical_targets(body, shape, pose, state.translation, model.pose_kind)
        z = fit_code(model, body, shape.float(), points, distances, iterations=iterations, points_per_step=2048,
                     seed=int(rng.integers(1 << 31)))
        with torch.no_grad(), network_precision():
            predicted = model.garment_udf(points[None], body, shape.float(),
                                          torch.as_tensor(z, dtype=torch.float32)[None])[0].float()
        # The median: bare thighs taken for cloth under a mini skirt must not decide it (the mean took such a
        # mini skirt for pants).
        errors[cls] = float(1000 * (predicted - distances).abs().median())
    out = labels.copy()
    out[lower] = LABELS[min(errors, key=errors.get)]
    return out, errors


def long_hair_by_models(body, state, target, labels, rng, iterations=60, limit=3000, models=None, drop=0.30,
                        margin=0.006):
    """Labels with the points of the upper back that lie outside the top's surface given to the hair, and how
    many. Only where the head has hair (at least 200 points) and the back is labelled as the top."""
    if np.sum(labels == LABELS["hair"]) < 200:
        return labels, 0
    model = model_for("upper", body, models)
    _, parts = body_offsets(body, state, target.points)
    trunk = np.nonzero((labels == LABELS["upper"]) & np.isin(parts, [PART_INDEX["torso"], PART_INDEX["neck"]]))[0]
    with torch.no_grad():
        shape, pose = state.shape(), state.pose()
        # The top's canonical pose (the T-pose), where "behind and below the neck" is measured too.
        unposed = body.unpose_points(torch.as_tensor(target.points[trunk], dtype=body.dtype)[None], shape, pose,
                                     state.translation, kind=model.pose_kind)[0]
        neck = body.canonical_output(shape, model.pose_kind).joints[0, JOINT_INDEX["neck"]].numpy()
    behind = (unposed[:, 2].numpy() < neck[2] - 0.02) & (unposed[:, 1].numpy() > neck[1] - drop)
    back, unposed = trunk[behind], unposed[torch.as_tensor(behind)].float()
    if not len(back):
        return labels, 0
    without = labels.copy()
    without[back] = IGNORE_LABEL
    samples = GarmentSamples(target.with_labels(without), "upper", rng, 1.0, limit=limit)
    points, distances = samples.canonical_targets(body, shape, pose, state.translation, model.pose_kind)
    z = fit_code(model, body, shape.float(), points, distances, iterations=iterations, points_per_step=2048,
                 seed=int(rng.integers(1 << 31)))
    with torch.no_grad(), network_precision():
        values = model.garment_udf(unposed[None], body, shape.float(), torch.as_tensor(z, dtype=torch.float32)[None])[0]
    hair = back[values.float().numpy() > model.threshold + margin]
    out = labels.copy()
    out[hair] = LABELS["hair"]
    return out, len(hair)


def clothed_share(vertices: np.ndarray, target) -> float:
    """Share of a posed garment's vertices whose nearest scan point lies within CLOTHED_REACH and is labelled
    as a garment: where the scan shows the garment, or one worn over it."""
    distance, nearest = target.tree.query(vertices, workers=-1)
    return float(np.mean((distance < CLOTHED_REACH) & (target.labels[nearest] != LABELS["skin"])))


def model_threshold(models):
    return max(m.threshold for m in models.values())
