"""Labels for an unlabelled scan from the shipped segmentation network, smoothed on the scan's neighbour graph
and made to agree with the garment models.

The network's class probabilities are the data term of a graph cut over the neighbour graph (alpha
expansion, `gco`): a label changes along as short a border as the scores allow, so no speckle of one class
lies inside another. Then the labels are made to agree with what the garment models are: one lower garment
(every pants or skirt point takes the one of the two with more probability over them), hair that starts on
the scalp (a piece of hair that does not reach the head takes its next class), shoes only on the feet and
ankles, and no garment piece too small to be one.
"""
import os
from dataclasses import dataclass

import gco
import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree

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
MIN_PIECE = 60  # points: a garment piece smaller than this takes its next class
# Points the network labels on one scan: its neighbourhoods were learnt on wardrobe scans of about this many
# vertices, so a denser scan is labelled on a random subset of this size (each other point then takes its
# nearest labelled point's label): the neighbour graph spans the same centimetres on any scan.
SEGMENT_POINTS = 30000


@dataclass
class Segmenter:
    """The network and what it was trained with (its recipe, seed and held-out scores)."""

    net: SegmentNet
    record: dict

    def probabilities(self, features: ScanFeatures, colour: bool = True) -> np.ndarray:
        """Class probabilities (N, CLASS_COUNT) of the points; colour=False scores them as if colourless."""
        inputs = torch.as_tensor(network_input(features.values, features.neighbours))
        if not colour:
            inputs = without_colour(inputs)
        with torch.no_grad():
            return torch.softmax(self.net(inputs), 1).numpy()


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


def smoothed_labels(probabilities: np.ndarray, edges: np.ndarray, smoothness: float = SMOOTHNESS) -> np.ndarray:
    """Labels (N,) minimising -log p over the points plus `smoothness` per edge across a label change."""
    unary = -np.log(np.clip(probabilities, 1e-6, 1.0))
    pairwise = smoothness * (1 - np.eye(probabilities.shape[1]))
    # One expansion per label from the network's own labels: on 12 wardrobe scans it gave the labels of
    # expansions run to convergence (the same accuracy to 0.01 %) in 60 % of the time.
    return gco.cut_general_graph(edges, np.ones(len(edges)), unary.astype(np.float64), pairwise, n_iter=1,
                                 init_labels=probabilities.argmax(1).astype(np.int32)).astype(np.uint8)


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
    if graph is None or graph.points is not points:
        graph = ScanGraph.of(points, seed)
    subset = graph.subset
    features = scan_features(body, state, points[subset], normals[subset],
                             None if colours is None else colours[subset], neighbours=graph.neighbours)
    labels, _, notes = segment_points(features, segmenter, edges=graph.edges)
    return labels[graph.nearest], notes


def segment_points(features: ScanFeatures, segmenter: Segmenter | None = None, colour: bool = True,
                   edges: np.ndarray | None = None) -> tuple:
    """(labels (N,) uint8, probabilities (N, C), notes) for the points whose features these are; edges: the
    `graph_edges` of their neighbours, where known."""
    segmenter = segmenter or load_segmenter()
    probabilities = segmenter.probabilities(features, colour)
    edges = graph_edges(features.neighbours) if edges is None else edges
    labels = smoothed_labels(probabilities, edges)
    labels, notes = agreeing_labels(labels, probabilities, edges, features.parts)
    return labels, probabilities, notes
