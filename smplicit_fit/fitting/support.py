"""Pedestals, plinths and floor patches under a scanned person: found from the scan's horizontal cross-
sections and left out of the fit, so that the body stands on them instead of in them and no garment is
fitted to them.

A person's lowest cross-sections (the feet) are about as wide as those just above (the ankles and shins);
a support is a slab several times wider than what stands on it."""
import numpy as np

SLICE = 0.04  # metres: height of each cross-section
WIDER = 4.0  # a support's cross-section is at least this many times the area of what stands on it
# (6 missed 5 of 46 wardrobe pedestals, feet set wide on a block 0.66 m across; 4 misses 1 and finds no support
# under 90 scans without one; 3 finds 12 there)
NARROWER = 2.0  # and at least this many times that of every cross-section just above it
MAX_SUPPORT = 0.6  # metres: supports taller than this are not looked for
ABOVE = 0.12  # metres of narrow cross-sections above the drop that confirm legs stand there
MIN_POINTS = 10
STEP = 0.005  # metres: the support's top is placed to within this


def _area(points: np.ndarray, lo: float, hi: float) -> float:
    """Area (m^2) of the horizontal extent (2nd-98th percentile box) of the points with lo <= y < hi."""
    inside = points[(points[:, 1] >= lo) & (points[:, 1] < hi)]
    if len(inside) < MIN_POINTS:
        return 0.0
    lo_xz, hi_xz = np.percentile(inside[:, [0, 2]], [2, 98], axis=0)
    return float(np.prod(hi_xz - lo_xz))


def support_top(points: np.ndarray) -> float | None:
    """Height (y, metres, y up) of the top of a support under the person, or None when they stand on nothing
    the scanner saw."""
    floor = float(points[:, 1].min())
    base = _area(points, floor, floor + SLICE)
    if base == 0.0:
        return None
    for step in range(1, int(MAX_SUPPORT / SLICE)):
        lo = floor + step * SLICE
        if _area(points, lo, lo + SLICE) * NARROWER > base:
            continue
        # The first clearly narrower cross-section: a support's top if what stands there stays narrow and is
        # somewhere much narrower (legs on a slab), not just ankles above feet or a gap in a sparse scan.
        above = [_area(points, lo + k * SLICE, lo + (k + 1) * SLICE) for k in range(int(ABOVE / SLICE) + 1)]
        narrow = all(0.0 < a * NARROWER <= base for a in above)
        return _refined_top(points, lo, base) if narrow and min(above) * WIDER <= base else None
    return None


def _refined_top(points: np.ndarray, lo: float, base: float) -> float:
    """The support's top to within STEP: the lowest cross-section of SLICE height, starting in the slice
    below `lo`, that is already narrow. `lo` itself may lie up to SLICE above the top, and a cut there takes
    the feet of a person on a thin plinth with it (a statue's feet stand 6 cm tall on a 9 cm plinth)."""
    for start in np.arange(lo - SLICE + STEP, lo, STEP):
        if _area(points, start, start + SLICE) * NARROWER <= base:
            return float(start)
    return lo
