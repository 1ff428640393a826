"""What the segmentation knows of each scan point once the body is fitted inside the scan.

Per point (canonical frame, metres): the signed offset from the fitted body along its normal and the distance
to it; where on the body it lies (the nearest vertex's body part, left and right as one, and that vertex's
place on the rest-pose body, mirrored to one side); how the scan's normal agrees with the body's; its local
shape over a few centimetres (the offset smoothed over the neighbour graph at three scales, the step from
it, the spread, the flatness of the neighbourhood), which shows hems, cuffs and the rim of a shoe; how far
the part it lies on stands out from the body as a whole; and, where the scan has colours, the colour and
how far it is from the colour of the surely bare points (the front of the face and the hands). A scan
without colours has zeros in the colour block and its flag 0: the network is trained with colour dropped
at random, so both work.

`scan_features` returns the (N, F) float32 matrix in `FEATURE_NAMES` order and the neighbour graph (N, K):
each point's K nearest points (itself excluded; repeated itself where fewer lie within reach).
`network_input` adds what the neighbourhood holds: every feature diffused over the graph at CONTEXT_STEPS
(precomputed graph convolutions, as in SIGN), so that a per-point network sees the hem or the colour edge
a few centimetres away at the cost of a sparse product.
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse
import torch
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX, PART_NAMES
from ..geometry.normals import vertex_normals

NEIGHBOURS = 16  # points in each point's neighbourhood (the graph the network and the smoothing use)
REACH = 0.04  # metres: farther neighbours are not neighbours (across a gap between arm and trunk)
SMOOTHING_STEPS = (2, 8, 32)  # graph diffusion steps: about 1, 2.5 and 5 cm on a 50k-point scan
CONTEXT_STEPS = (2, 8, 24, 64)  # the network sees every feature as is and diffused over this many steps
OFFSET_CLIP = 0.15  # metres
# Body parts with left and right as one: what the labels depend on, not which side.
PART_GROUPS = ("torso", "neck", "head", "upperarm", "lowerarm", "hand", "upperleg", "lowerleg", "foot")
PART_GROUP = np.array([PART_GROUPS.index(name.rsplit("_", 1)[0]) for name in PART_NAMES])
BARE_PARTS = ("head", "hand")  # the face and the hands: the reference colour of skin
FEATURE_NAMES = (
    ["offset", "distance", "normal_agreement", "rest_x", "rest_y", "rest_z"]
    + [f"part_{name}" for name in PART_GROUPS]
    + [f"offset_smooth{n}" for n in SMOOTHING_STEPS] + [f"offset_step{n}" for n in SMOOTHING_STEPS]
    + [f"offset_spread{n}" for n in SMOOTHING_STEPS]
    + ["neighbour_max", "neighbour_min", "flatness", "part_median_offset", "part_high_offset", "body_median_offset"]
    + ["has_colour", "red", "green", "blue", "red_vs_skin", "green_vs_skin", "blue_vs_skin", "chroma_vs_skin",
       "brightness_vs_skin", "chroma_vs_skin_smooth", "brightness_vs_skin_smooth"]
)
COLOUR_START = FEATURE_NAMES.index("has_colour")  # the colour block: FEATURE_NAMES[COLOUR_START:]


@dataclass
class ScanFeatures:
    """The network's input for one scan: values (N, F) float32, neighbours (N, K) int64, and the body part
    (N,) of each point's nearest body vertex (PART_NAMES index), which the label rules use."""

    values: np.ndarray
    neighbours: np.ndarray
    parts: np.ndarray

    @property
    def coloured(self) -> bool:
        """Whether every point has a colour (the colour block's flag)."""
        return bool(self.values[:, COLOUR_START].all())

    @property
    def colours(self) -> np.ndarray:
        """(N, 3) the points' colours, 0..1 sRGB (zeros where the scan has none)."""
        return self.values[:, COLOUR_START + 1:COLOUR_START + 4].astype(np.float64)


def neighbour_graph(points: np.ndarray, workers: int = -1) -> np.ndarray:
    """(N, K) the NEIGHBOURS nearest points of each point within REACH (the point itself where fewer)."""
    k = min(NEIGHBOURS + 1, len(points))
    distance, nearest = cKDTree(points).query(points, k, workers=workers)
    own = np.arange(len(points))[:, None]
    nearest = np.where(np.isfinite(distance) & (distance < REACH), nearest, own)[:, 1:]
    if nearest.shape[1] < NEIGHBOURS:
        nearest = np.concatenate([nearest, np.repeat(own, NEIGHBOURS - nearest.shape[1], 1)], 1)
    return nearest.astype(np.int64)


def _averaging(neighbours: np.ndarray) -> scipy.sparse.csr_matrix:
    """Row-stochastic (N, N): each point and its neighbours, equally."""
    n, k = neighbours.shape
    rows = np.repeat(np.arange(n), k + 1)
    cols = np.concatenate([np.arange(n)[:, None], neighbours], 1).ravel()
    return scipy.sparse.csr_matrix((np.full(len(rows), 1.0 / (k + 1)), (rows, cols)), shape=(n, n))


def _smoothed(averaging, values: np.ndarray, steps) -> list:
    """values (N, C) after each number of diffusion steps in `steps` (increasing)."""
    out, current, done = [], values, 0
    for step in steps:
        for _ in range(step - done):
            current = averaging @ current
        done = step
        out.append(current)
    return out


def network_input(values: np.ndarray, neighbours: np.ndarray) -> np.ndarray:
    """(N, F * (1 + len(CONTEXT_STEPS))) float32: the features and each diffusion of them. Nothing of the whole
    scan at once: a per-part summary of the outfit, given to every point, let the network tell its training
    scans apart and learn them by heart (held-out accuracy rose without it, the worst scan most)."""
    averaging = _averaging(neighbours).astype(np.float32)
    values = np.asarray(values, np.float32)
    return np.concatenate([values] + _smoothed(averaging, values, CONTEXT_STEPS), 1)


def input_width() -> int:
    """Columns of `network_input`: what a network file must have been trained on."""
    return len(FEATURE_NAMES) * (1 + len(CONTEXT_STEPS))


def colour_columns(count: int) -> np.ndarray:
    """Which of network_input's columns (of scans with `count` features) belong to a colour block."""
    copies = 1 + len(CONTEXT_STEPS)
    return np.concatenate([np.arange(COLOUR_START, count) + k * count for k in range(copies)])


def without_colour(inputs: torch.Tensor, rows=None) -> torch.Tensor:
    """Network inputs (N, D) as a scan without colours gives them (zeros in every colour block), for all rows
    or the chosen ones (a bool mask (N,))."""
    columns = colour_columns(len(FEATURE_NAMES))
    out = inputs.clone()
    if rows is None:
        out[:, columns] = 0
    else:
        out[np.ix_(rows.numpy(), columns)] = 0
    return out


def _flatness(points, neighbours) -> np.ndarray:
    """Smallest over summed eigenvalue (N,) of each neighbourhood's covariance: 0 flat, 1/3 a ball."""
    around = points[neighbours] - points[:, None]
    covariance = np.einsum("nki,nkj->nij", around, around) / neighbours.shape[1]
    values = np.linalg.eigvalsh(covariance)
    return values[:, 0] / np.maximum(values.sum(1), 1e-12)


def _chroma(colours) -> np.ndarray:
    return colours[:, :2] / np.maximum(colours.sum(1, keepdims=True), 1e-3)


def body_geometry(body, state):
    """Posed vertices (V, 3) and unit normals (V, 3) of the fitted body, and its rest-pose (T-pose) vertices
    (V, 3) relative to the pelvis joint, mirrored to x >= 0."""
    with torch.no_grad():
        output = state.body_output()
        vertices = output.vertices[0]
        normals = vertex_normals(vertices, torch.as_tensor(body.faces)).numpy()
        rest = body.canonical_output(state.shape(), "t_pose")
        rest_vertices = (rest.vertices[0] - rest.joints[0, JOINT_INDEX["pelvis"]]).numpy()
    rest_vertices[:, 0] = np.abs(rest_vertices[:, 0])
    return vertices.numpy().astype(np.float64), normals.astype(np.float64), rest_vertices.astype(np.float64)


def scan_features(body, state, points: np.ndarray, normals: np.ndarray, colours=None,
                  workers: int = -1, neighbours: np.ndarray | None = None) -> ScanFeatures:
    """Features of scan points (N, 3) with unit normals (N, 3), canonical frame, under the body `state`
    fitted inside them; colours (N, 3) uint8 or None; neighbours: their `neighbour_graph`, where known."""
    vertices, body_normals, rest = body_geometry(body, state)
    distance, nearest = cKDTree(vertices).query(points, workers=workers)
    offset = np.clip(((points - vertices[nearest]) * body_normals[nearest]).sum(1), -OFFSET_CLIP, OFFSET_CLIP)
    parts = body.part_labels[nearest]
    groups = PART_GROUP[parts]
    neighbours = neighbour_graph(points, workers) if neighbours is None else neighbours
    averaging = _averaging(neighbours)
    smooth = _smoothed(averaging, np.stack([offset, offset**2], 1), SMOOTHING_STEPS)
    columns = [offset, np.minimum(distance, OFFSET_CLIP), (normals * body_normals[nearest]).sum(1), *rest[nearest].T]
    columns += list(np.eye(len(PART_GROUPS))[groups].T)
    columns += [s[:, 0] for s in smooth] + [offset - s[:, 0] for s in smooth]
    columns += [np.sqrt(np.maximum(s[:, 1] - s[:, 0] ** 2, 0)) for s in smooth]
    around = offset[neighbours]
    columns += [around.max(1), around.min(1), _flatness(points, neighbours)]
    part_median = np.zeros(len(PART_GROUPS))
    part_high = np.zeros(len(PART_GROUPS))
    for g in np.unique(groups):
        part_median[g] = np.median(offset[groups == g])
        part_high[g] = np.quantile(offset[groups == g], 0.9)
    columns += [part_median[groups], part_high[groups], np.full(len(points), np.median(offset))]
    columns += _colour_columns(colours, offset, groups, rest[nearest], averaging)
    values = np.stack(columns, 1).astype(np.float32)
    assert values.shape[1] == len(FEATURE_NAMES)
    return ScanFeatures(values, neighbours, parts)


def _colour_columns(colours, offset, groups, rest, averaging) -> list:
    """The colour block: zeros without colours; else the colour, its difference from the bare reference's
    (the median colour of the face's front and the hands, close to the body) and that difference smoothed."""
    count = len(offset)
    width = len(FEATURE_NAMES) - COLOUR_START
    if colours is None:
        return [np.zeros(len(offset))] * width
    colour = np.asarray(colours, np.float64)[:, :3] / 255
    bare = np.isin(groups, [PART_GROUPS.index(p) for p in BARE_PARTS]) & (np.abs(offset) < 0.006)
    face = (groups == PART_GROUPS.index("head")) & (rest[:, 2] > 0.05)
    bare &= face | (groups == PART_GROUPS.index("hand"))
    if bare.sum() < 20:
        bare = np.abs(offset) < 0.004
    if bare.sum() < 20:
        return [np.zeros(count)] * width
    reference = np.median(colour[bare], axis=0)
    difference = colour - reference
    chroma = np.linalg.norm(_chroma(colour) - _chroma(reference[None]), axis=1)
    brightness = np.log((colour.sum(1) + 0.02) / (reference.sum() + 0.02))
    smooth = _smoothed(averaging, np.stack([chroma, brightness], 1), (8,))[0]
    return [np.ones(count), *colour.T, *difference.T, chroma, brightness, smooth[:, 0], smooth[:, 1]]
