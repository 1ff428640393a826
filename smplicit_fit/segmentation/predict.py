"""Labels for an unlabelled scan from the shipped segmentation network, smoothed on the scan's neighbour graph
and made to agree with the garment models.

The network's class probabilities are the data term of a graph cut over the neighbour graph (alpha
expansion, `gco`): a label changes along as short a border as the scores allow, so no speckle of one class
lies inside another. Where the scan has colours, the network scores it with and without them, blended (a
network given colours reads a top of the skin's colour as skin). Each class found then gets a colour model
made on the scan itself (a smoothed CIELAB histogram of the points it surely holds, as in GrabCut), and the
cut runs again with the probabilities weighted by how well each point's colour fits each class. The network
sees a few centimetres; the colour models see the whole scan, so a waistband under a top's hem goes with the
rest of its garment's colour. Then the labels are made to agree with what the garment models are: one lower
garment (every pants or skirt point takes the one of the two with more probability over them) and none of
it on the feet or the arms, hair that starts on the scalp (a piece of hair that does not reach the head
takes its next class), shoes only on the feet and ankles, and no garment piece too small to be one.
"""
import os
from dataclasses import dataclass

import gco
import numpy as np
import torch
import trimesh
from scipy.ndimage import gaussian_filter
from scipy.spatial import cKDTree
from skimage.color import rgb2lab

from ..body import PART_INDEX
from ..errors import InputError
from ..garment_classes import LABELS
from .features import (
    FEATURE_NAMES,
    ScanFeatures,
    input_width,
    neighbour_graph,
    network_input,
    scan_features,
    without_colour,
)
from .network import SegmentNet

WEIGHTS = os.path.join(os.path.dirname(__file__), "weights", "segment.pt")
SMOOTHNESS = 0.6  # graph-cut cost of one neighbour pair with different labels, in units of -log(probability)
SHOE_PARTS = ("foot_l", "foot_r", "lowerleg_l", "lowerleg_r")
# A piece of the lower garment lying mostly off these is not one: trousers and skirts end above the feet (a bench
# scan's shoe tops, labelled skirt, pulled its fitted skirt down to the feet: 26 mm off the scan), and no hand
# wears them (the statue's raised hand, labelled pants, gave a pair of pants fitted 555 mm off its points).
LOWER_GARMENT_PARTS = ("torso", "upperleg_l", "upperleg_r", "lowerleg_l", "lowerleg_r")
MIN_PIECE = 60  # points: a garment piece smaller than this takes its next class
# Points the network labels on one scan: its neighbourhoods were learnt on wardrobe scans of about this many
# vertices, so a denser scan is labelled on a random subset of this size (each other point then takes its
# nearest labelled point's label): the neighbour graph spans the same centimetres on any scan.
SEGMENT_POINTS = 30000
# Colour, measured on the 20 held-out training scans (their first and second body fits' features) and on the
# 8 scans of bench_segment (the fit's last segment stage), as median / worst vertex accuracy:
# - the per-scan colour models at weight 1, 2, 4 and 8 over the network given colours took the held-out second
#   fits from 97.3 / 88.3 % to 98.3, 98.9, 99.6 and 99.6 % (worst 89.4, 91.5, 91.5, 90.5 %); no scan got worse;
# - the network given colours reads a tight top of the skin's colour as skin, which colour models cannot
#   undo (bench scan_002: 74.8 %); scored colourless, it finds the top (89.7 %) but loses 3 to 4 points on two
#   other bench scans. Blending the two, coloured ** s * colourless ** (1 - s), at s = 1, 0.5, 0.25, 0:
#   bench 97.5 / 74.8, 97.6 / 79.5, 97.4 / 82.7, 96.0 / 89.7 %; held-out first fits 99.2 / 87.7,
#   99.5 / 90.6, 99.5 / 90.9, 99.7 / 90.0 %; second fits 99.5 / 91.5, 99.8 / 92.7, 99.8 / 93.5,
#   99.9 / 94.1 %. s = 0.25 has the best mean on the bench scans and gives up little elsewhere.
NETWORK_COLOUR_SHARE = 0.25  # s above: the coloured network's share of the blend
COLOUR_WEIGHT = 4.0  # exponent of a point's colour posterior against the network's probabilities
COLOUR_BINS = (10, 16, 16)  # CIELAB histogram bins: L* over 0..100, a* and b* over -60..60
COLOUR_RANGE = (np.array([0.0, -60.0, -60.0]), np.array([100.0, 60.0, 60.0]))
COLOUR_BLUR = 1.0  # histogram smoothing, in bins: shading and prints spread a garment's colours
CONFIDENT = 0.8  # a class's colour model is made from the points the cut gave it with at least this probability
MIN_MODEL_POINTS = 200  # a class found on fewer points gets no colour model (its points' colour term is flat)


@dataclass
class Segmenter:
    """The network and what it was trained with (its recipe, seed and held-out scores)."""

    net: SegmentNet
    record: dict

    def probabilities(self, features: ScanFeatures, colour: bool = True) -> np.ndarray:
        """Class probabilities (N, CLASS_COUNT) of the points: where they have colours (and colour=True), the
        network's scores with and without them blended (NETWORK_COLOUR_SHARE), else as if colourless."""
        inputs = torch.as_tensor(network_input(features.values, features.neighbours))
        with torch.no_grad():
            plain = torch.softmax(self.net(without_colour(inputs)), 1).double()
            if not (colour and features.coloured):
                return plain.numpy()
            coloured = torch.softmax(self.net(inputs), 1).double()
        blend = coloured ** NETWORK_COLOUR_SHARE * plain ** (1 - NETWORK_COLOUR_SHARE)
        return (blend / blend.sum(1, keepdim=True)).numpy()


_LOADED = {}


def load_segmenter(path: str = WEIGHTS) -> Segmenter:
    """The network in `path` (default: the shipped one), loaded once per process."""
    if path not in _LOADED:
        if not os.path.isfile(path):
            raise InputError(f"no segmentation network at {path}: train one with `smplicit-fit train segment`")
        record = torch.load(path, map_location="cpu", weights_only=True)
        if record["features"] != list(FEATURE_NAMES) or record["inputs"] != input_width():
            raise InputError(f"{path} was trained on other features; retrain it with `smplicit-fit train segment`")
        net = SegmentNet(record["inputs"], record["width"], record["layers"])
        net.load_state_dict(record["state"])
        net.eval()
        _LOADED[path] = Segmenter(net, record)
    return _LOADED[path]


def graph_edges(neighbours: np.ndarray) -> np.ndarray:
    """Unique undirected pairs (E, 2), smaller index first, of a neighbour graph (N, K); no self pairs."""
    count = len(neighbours)
    rows = np.repeat(np.arange(count, dtype=np.int64), neighbours.shape[1])
    cols = neighbours.ravel().astype(np.int64)
    low, high = np.minimum(rows, cols), np.maximum(rows, cols)
    keys = np.unique((low * count + high)[low != high])  # a pair as one int64: a 1-D unique, 2x a row-wise one
    return np.stack([keys // count, keys % count], 1).astype(np.int32)


@dataclass
class ScanGraph:
    """What the segmentation needs of the scan points alone, made once per fit for all its segment stages:
    the labelled subset (M,) of the points (N, 3), its neighbour graph (M, K) and edges (E, 2), and each
    point's nearest subset point (N,), which passes the labels on."""

    points: np.ndarray
    subset: np.ndarray
    neighbours: np.ndarray
    edges: np.ndarray
    nearest: np.ndarray

    @classmethod
    def of(cls, points: np.ndarray, seed: int = 0) -> "ScanGraph":
        subset = np.arange(len(points))
        if len(points) > SEGMENT_POINTS:
            subset = np.sort(np.random.default_rng(seed).choice(len(points), SEGMENT_POINTS, replace=False))
        neighbours = neighbour_graph(points[subset])
        nearest = (cKDTree(points[subset]).query(points, workers=-1)[1] if len(subset) < len(points)
                   else np.arange(len(points)))
        return cls(points, subset, neighbours, graph_edges(neighbours), nearest)

    @classmethod
    def reused(cls, graph: "ScanGraph | None", points: np.ndarray, seed: int = 0) -> "ScanGraph":
        """`graph` where it was made of these very points, else a new one of them."""
        return graph if graph is not None and graph.points is points else cls.of(points, seed)


def smoothed_labels(probabilities: np.ndarray, edges: np.ndarray, smoothness: float = SMOOTHNESS) -> np.ndarray:
    """Labels (N,) minimising -log p over the points plus `smoothness` per edge across a label change."""
    unary = -np.log(np.clip(probabilities, 1e-6, 1.0))
    pairwise = smoothness * (1 - np.eye(probabilities.shape[1]))
    # One expansion per label from the network's own labels: on 12 wardrobe scans it gave the labels of
    # expansions run to convergence (the same accuracy to 0.01 %) in 60 % of the time.
    return gco.cut_general_graph(edges, np.ones(len(edges)), unary.astype(np.float64), pairwise, n_iter=1,
                                 init_labels=probabilities.argmax(1).astype(np.int32)).astype(np.uint8)


def colour_posterior(colours: np.ndarray, labels: np.ndarray, probabilities: np.ndarray) -> np.ndarray:
    """(N, C) how well each point's colour fits each class, summing to 1 over the classes: each class's
    colour histogram, made from the points (N,) `labels` gives it with a network probability of at least
    CONFIDENT, read at the point's colour (N, 3) in 0..1 sRGB. A class without a model reads a flat histogram,
    so it neither gains nor loses points by colour."""
    lab = rgb2lab(np.clip(colours, 0.0, 1.0)[None])[0]
    low, high = COLOUR_RANGE
    bins = np.array(COLOUR_BINS)
    cells = np.ravel_multi_index(np.clip(((lab - low) / (high - low) * bins).astype(int), 0, bins - 1).T, bins)
    likelihood = np.full(probabilities.shape, 1.0 / bins.prod())
    for label in range(probabilities.shape[1]):
        sure = (labels == label) & (probabilities[:, label] >= CONFIDENT)
        if sure.sum() < MIN_MODEL_POINTS:
            continue
        counts = np.bincount(cells[sure], minlength=bins.prod()).reshape(COLOUR_BINS).astype(np.float64)
        histogram = gaussian_filter(counts, COLOUR_BLUR) + 1e-3 * sure.sum() / bins.prod()  # no colour is impossible
        likelihood[:, label] = (histogram / histogram.sum()).ravel()[cells]
    return likelihood / likelihood.sum(1, keepdims=True)


def _pieces(labels, edges, chosen) -> np.ndarray:
    """Connected piece index (N,) of the chosen points over the graph's edges (-1 elsewhere)."""
    keep = chosen[edges[:, 0]] & chosen[edges[:, 1]]
    pieces = trimesh.graph.connected_component_labels(edges[keep], node_count=len(labels))
    return np.where(chosen, pieces, -1)


def _next_class(probabilities, points, excluded) -> np.ndarray:
    scores = probabilities[points].copy()
    scores[:, excluded] = -1
    return scores.argmax(1).astype(np.uint8)


def agreeing_labels(labels, probabilities, edges, parts) -> tuple:
    """Labels made to agree with the garment models (module docstring), and notes on what changed."""
    out = labels.copy()
    notes = []
    lower = np.isin(out, [LABELS["pants"], LABELS["skirt"]])
    if lower.any():
        chosen = "pants" if probabilities[lower, LABELS["pants"]].sum() >= probabilities[lower, LABELS["skirt"]].sum() \
            else "skirt"
        out[lower] = LABELS[chosen]
        pieces = _pieces(out, edges, lower)
        off_legs = ~np.isin(parts, [PART_INDEX[p] for p in LOWER_GARMENT_PARTS])
        count = len(out)
        mostly_off = (np.bincount(pieces[lower & off_legs], minlength=count)
                      > 0.5 * np.bincount(pieces[lower], minlength=count))
        stray = lower & mostly_off[np.maximum(pieces, 0)]
        if stray.any():
            out[stray] = _next_class(probabilities, stray, [LABELS["pants"], LABELS["skirt"]])
            notes.append(f"{int(stray.sum())} lower-garment points off the hips and legs (feet, arms, head) taken "
                         "as the next class")
    shoes = out == LABELS["shoes"]
    off_feet = shoes & ~np.isin(parts, [PART_INDEX[p] for p in SHOE_PARTS])
    out[off_feet] = _next_class(probabilities, off_feet, [LABELS["shoes"]])
    hair = out == LABELS["hair"]
    if hair.any():
        pieces = _pieces(out, edges, hair)
        on_head = np.unique(pieces[hair & (parts == PART_INDEX["head"])])
        loose = hair & ~np.isin(pieces, on_head)
        if loose.any():
            out[loose] = _next_class(probabilities, loose, [LABELS["hair"]])
            notes.append(f"{int(loose.sum())} hair-like points that do not reach the scalp taken as the next class")
    for name, label in LABELS.items():
        if name == "skin" or not np.any(out == label):
            continue
        pieces = _pieces(out, edges, out == label)
        sizes = np.bincount(pieces[pieces >= 0])
        small = (out == label) & (sizes[np.maximum(pieces, 0)] < MIN_PIECE)
        out[small] = _next_class(probabilities, small, [label])
    return out, notes


def segment_scan_points(body, state, points, normals, colours=None, segmenter: Segmenter | None = None,
                        seed: int = 0, graph: ScanGraph | None = None) -> tuple:
    """(labels (N,) uint8, notes) of scan points (N, 3) with unit normals (N, 3), canonical frame, around the
    fitted body `state`; colours (N, 3) uint8 or None. At most SEGMENT_POINTS of them are labelled by the
    network (a seeded subset), the rest by their nearest labelled point. graph: the points' `ScanGraph`
    where an earlier segmentation of the same points made it (else made here from the seed)."""
    graph = ScanGraph.reused(graph, points, seed)
    subset = graph.subset
    features = scan_features(body, state, points[subset], normals[subset],
                             None if colours is None else colours[subset], neighbours=graph.neighbours)
    labels, _, notes = segment_points(features, segmenter, edges=graph.edges)
    return labels[graph.nearest], notes


def segment_points(features: ScanFeatures, segmenter: Segmenter | None = None, colour: bool = True,
                   edges: np.ndarray | None = None) -> tuple:
    """(labels (N,) uint8, probabilities (N, C), notes) for the points whose features these are; edges: the
    `graph_edges` of their neighbours, where known. The probabilities are the network's, weighted by the colour
    models where the points have colour (module docstring); colour=False leaves the colours out."""
    segmenter = segmenter or load_segmenter()
    probabilities = segmenter.probabilities(features, colour)
    edges = graph_edges(features.neighbours) if edges is None else edges
    labels = smoothed_labels(probabilities, edges)
    if colour and features.coloured:
        weighted = probabilities * colour_posterior(features.colours, labels, probabilities) ** COLOUR_WEIGHT
        probabilities = weighted / weighted.sum(1, keepdims=True)
        labels = smoothed_labels(probabilities, edges)
    labels, notes = agreeing_labels(labels, probabilities, edges, features.parts)
    return labels, probabilities, notes
