"""Garments kept under the ones worn over them after an edit, without the scan: each garment made again comes
out of its model whole, and a trouser waist or a skirt's band would show through the top over it (the fit
lowered it under the top where the scan showed the top; an edit has no scan to look at).

Which garment is worn over which is kept from the outfit before the edit, measured where both covered the
body; a pair that was not there before takes the usual order (OUTERMOST_FIRST). Wherever the outer garment
covers the body, the inner one is lowered under its inner side (`fitting.layering.lower_under`).
"""
import numpy as np
import trimesh

from ..fitting.layering import body_heights, lower_under

# The usual order of garments from the outside in: hair over a top, a top over the skirt or trousers' waist,
# a skirt over leggings, trousers' hems over shoes.
OUTERMOST_FIRST = ("hair", "upper", "skirt", "pants", "shoes")
SHARED_VERTICES = 50  # body vertices two garments must both cover for their order to be read off them
# Lowered only where the outer garment's own vertices cover the body, and not spread past: there the outer
# garment hides the dent, while beyond its hem a spread dent showed (the scan's patchy labels, which the fit's
# spread is for, are not there to smooth over).
SPREAD = 0
FILL_ROUNDS = 0


def worn_over(garments: dict, body_vertices: np.ndarray, body_faces: np.ndarray) -> set:
    """{(inner, outer)} of posed garments {class: (vertices, faces)} (canonical frame): for each pair covering
    the same body vertices, the one further from the body over them is worn over the other."""
    normals = np.asarray(trimesh.Trimesh(body_vertices, body_faces, process=False).vertex_normals)
    nearest, height = body_heights(garments, body_vertices, normals)
    pairs = set()
    classes = list(garments)
    for i, a in enumerate(classes):
        for b in classes[i + 1:]:
            shared = np.intersect1d(nearest[a], nearest[b])
            if len(shared) < SHARED_VERTICES:
                continue
            over_a = _median_height(nearest[a], height[a], shared)
            over_b = _median_height(nearest[b], height[b], shared)
            pairs.add((a, b) if over_b > over_a else (b, a))
    return pairs


def usual_order(classes) -> set:
    """{(inner, outer)} for every pair of classes, by OUTERMOST_FIRST."""
    rank = {cls: OUTERMOST_FIRST.index(cls) for cls in classes}
    return {(a, b) for a in classes for b in classes if rank[b] < rank[a]}


def keep_under(garments: dict, body_vertices: np.ndarray, body_faces: np.ndarray, before: set) -> dict:
    """{class: (V, 3) displacement} of posed garments (canonical frame) that lowers each under the garments
    worn over it: the pairs of `before` ({(inner, outer)} of the outfit before the edit), the usual order for
    the others."""
    order = {pair for pair in before if pair[0] in garments and pair[1] in garments}
    decided = {frozenset(pair) for pair in order}
    order |= {pair for pair in usual_order(list(garments)) if frozenset(pair) not in decided}
    covered = {(cls, outer): np.ones(len(garments[cls][0]), bool) for cls in garments for outer in garments
               if outer != cls}
    return lower_under(garments, body_vertices, body_faces, covered, order, spread=SPREAD, fill_rounds=FILL_ROUNDS)


def _median_height(nearest: np.ndarray, height: np.ndarray, shared: np.ndarray) -> float:
    return float(np.median(height[np.isin(nearest, shared)]))
