"""Guessing a scan's units and up axis from its shape, for files that do not say.

Both guesses assume the scan is one standing person: the longest bounding-box extent is the
height, and the surface is heavier above mid-height (torso, head and arms outweigh the legs).
"""
import numpy as np

from ..errors import InputError

UNIT_SCALE = {"m": 1.0, "cm": 0.01, "mm": 0.001}
UNIT_NAMES = {"m": "metres", "cm": "centimetres", "mm": "millimetres"}
MIN_HEIGHT_M = 0.3
MAX_HEIGHT_M = 3.0
# Extents within this ratio of the longest are treated as a tie (arm span in a T-pose ~ height).
_TIE_RATIO = 0.9
_AXIS_NAMES = "xyz"


def detect_units(height: float) -> tuple[str, str | None]:
    """Units ('m'|'cm'|'mm') implied by the longest extent `height` in file units, and a note for the user.

    height > 300 reads as millimetres, 10 < height <= 300 as centimetres, otherwise metres (no note).
    People are 0.3-3 m tall: 30-300 in centimetres, 300-3000 in millimetres. (A cut at 100 would read
    every adult scanned in centimetres, 150-200, as millimetres.)
    """
    if height > 300:
        units = "mm"
    elif height > 10:
        units = "cm"
    else:
        return "m", None
    note = (
        f"units look like {UNIT_NAMES[units]} (height {height:.1f}): scaled by {UNIT_SCALE[units]:g}; "
        "pass --units to override"
    )
    return units, note


def check_height(height: float, units: str, name: str) -> None:
    """Raise InputError unless the longest extent (file units) is a plausible person height in `units`."""
    metres = height * UNIT_SCALE[units]
    if MIN_HEIGHT_M <= metres <= MAX_HEIGHT_M:
        return
    size = "small" if metres < MIN_HEIGHT_M else "large"
    raise InputError(
        f"{name} is {metres:.3g} m tall read as {UNIT_NAMES[units]} ({height:.4g} in the file): "
        f"too {size} for a person ({MIN_HEIGHT_M:g}-{MAX_HEIGHT_M:g} m); pass the right --units, "
        "or crop the scan to the person"
    )


def detect_up(points: np.ndarray, centroid: np.ndarray) -> tuple[str, str]:
    """Up axis ('+x' ... '-z') of a standing person, and a note for the user.

    points (N, 3) in the file's frame; centroid (3,) the surface's (area- or point-weighted) centroid.
    The axis is the one of the longest extent; among near-ties (a T-pose spans about its height) the
    one along which the surface is least symmetric. Up points to the end whose cross-section is
    clearly smaller (a head, against two feet or a pedestal); when the two ends are alike, from the
    bounding-box midpoint towards the centroid (torso, head and arms outweigh the legs).
    """
    lo, hi = points.min(axis=0), points.max(axis=0)
    extent = hi - lo
    offset = (centroid - (lo + hi) / 2) / np.maximum(extent, 1e-12)
    longest = int(np.argmax(extent))
    ties = np.flatnonzero(extent >= _TIE_RATIO * extent[longest])
    axis = int(ties[np.argmax(np.abs(offset[ties]))]) if len(ties) > 1 else longest
    sign = "+" if offset[axis] >= 0 else "-"
    ends = _end_spreads(points, axis, lo[axis], hi[axis])
    if ends is not None and max(ends) > 1.5 * min(ends):
        sign = "+" if ends[1] < ends[0] else "-"
    up = f"{sign}{_AXIS_NAMES[axis]}"
    if len(ties) > 1:
        tied = " and ".join(_AXIS_NAMES[i] for i in ties)
        how = f"extents along {tied} nearly equal; picked the less symmetric one"
    else:
        how = "longest extent"
    return up, f"up axis detected as {up} ({how}); pass --up to override"


def _end_spreads(points, axis, lo, hi, share=0.08):
    """Cross-section areas (bounding boxes across the axis) of the lowest and highest `share` of the extent."""
    height = hi - lo
    others = [k for k in range(3) if k != axis]
    spreads = []
    for end in (points[:, axis] < lo + share * height, points[:, axis] > hi - share * height):
        if end.sum() < 3:
            return None
        box = np.ptp(points[end][:, others], axis=0)
        spreads.append(float(box[0] * box[1]))
    return spreads


def validate_units(units: str) -> str:
    """`units` if it is 'm', 'cm' or 'mm'; otherwise a one-line InputError."""
    if units not in UNIT_SCALE:
        raise InputError(f"unknown units {units!r}: use m, cm or mm")
    return units
