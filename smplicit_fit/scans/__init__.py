"""Reading scans of dressed people (PLY/OBJ/OFF/STL, meshes or point clouds) into the canonical frame.

read_scan gives a Scan: points in metres with +y up, optional faces, per-vertex labels and colours,
and the transform back to the file's own frame. write_scan_ply writes labelled scans back out.
"""
from .labels import IGNORE_LABEL, LABEL_IDS, LABEL_NAMES, read_labels, validate_labels
from .reader import MIN_POINTS, SCAN_EXTENSIONS, Scan, read_scan
from .subsample import subsample_indices
from .units import UNIT_SCALE, detect_units, detect_up
from .writer import write_scan_ply

__all__ = [
    "IGNORE_LABEL",
    "LABEL_IDS",
    "LABEL_NAMES",
    "MIN_POINTS",
    "SCAN_EXTENSIONS",
    "Scan",
    "UNIT_SCALE",
    "detect_units",
    "detect_up",
    "read_labels",
    "read_scan",
    "subsample_indices",
    "validate_labels",
    "write_scan_ply",
]
