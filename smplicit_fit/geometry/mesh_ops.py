"""Triangle-mesh operations: cutting along a scalar field, cleaning, smoothing, components, topology.

A garment's openings (neck, hem, cuffs, front) are exact isolines of smooth fields, so its boundary
loops are clean and their number is its topology.
"""
import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def cut_by_field(vertices: np.ndarray, faces: np.ndarray, keep: np.ndarray):
    """Keep the part of a triangle mesh where the per-vertex field `keep` (V,) is positive.

    Triangles crossing the zero level are split at the linearly interpolated crossings, which are shared
    between neighbouring triangles, so the new boundary is a clean polyline.
    """
    keep = np.asarray(keep, float)
    keep = np.where(np.abs(keep) < 1e-9, 1e-9, keep)  # no vertex exactly on the level
    positive = keep > 0
    count = positive[faces].sum(1)
    kept = [faces[count == 3]]
    mixed = faces[(count == 1) | (count == 2)]
    new_vertices = [vertices]
    if len(mixed):
        # Crossing point of every edge with one positive and one negative end, deduplicated by edge.
        edges = np.concatenate([mixed[:, [0, 1]], mixed[:, [1, 2]], mixed[:, [2, 0]]])
        crossing = positive[edges[:, 0]] != positive[edges[:, 1]]
        edges = np.sort(edges[crossing], axis=1)
        edges, inverse = np.unique(edges, axis=0, return_inverse=True)
        a, b = edges[:, 0], edges[:, 1]
        t = keep[a] / (keep[a] - keep[b])
        points = vertices[a] + t[:, None] * (vertices[b] - vertices[a])
        base = len(vertices)
        new_vertices.append(points)
        edge_index = {(int(u), int(v)): base + i for i, (u, v) in enumerate(edges)}

        def crossing_vertex(u, v):
            return edge_index[(u, v) if u < v else (v, u)]

        pieces = []
        for tri in mixed:
            pos = positive[tri]
            # Rotate so the lone vertex (positive if one, negative if two) comes first; winding is kept.
            lone = int(np.nonzero(pos if pos.sum() == 1 else ~pos)[0][0])
            i0, i1, i2 = (int(tri[(lone + k) % 3]) for k in range(3))
            c01, c02 = crossing_vertex(i0, i1), crossing_vertex(i0, i2)
            if pos.sum() == 1:
                pieces.append((i0, c01, c02))
            else:
                pieces.append((c01, i1, i2))
                pieces.append((c01, i2, c02))
        kept.append(np.asarray(pieces, dtype=np.int64).reshape(-1, 3))
    all_vertices = np.concatenate(new_vertices)
    all_faces = np.concatenate(kept)
    return compact(all_vertices, all_faces)


def compact(vertices, faces):
    """Drop unreferenced vertices and renumber (in their order: the referenced indices, sorted)."""
    referenced = np.zeros(len(vertices), bool)
    referenced[np.asarray(faces).ravel()] = True
    used = np.flatnonzero(referenced)  # np.unique(faces) without sorting the faces' repeats
    remap = np.full(len(vertices), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return vertices[used], remap[faces]


def largest_component(vertices, faces):
    """The connected piece with the most faces (cuts leave small islands, e.g. around the head)."""
    if len(faces) == 0:
        return vertices, faces
    labels = trimesh.graph.connected_component_labels(trimesh.graph.face_adjacency(faces), node_count=len(faces))
    biggest = np.bincount(labels).argmax()
    return compact(vertices, faces[labels == biggest])


def unique_edges(faces):
    """Sorted distinct (E, 2) edges (lower vertex first) and how many faces use each.

    Each edge is one int64 key (low * n + high), which sorts in the same order as the pairs: the same
    result as np.unique(..., axis=0), which sorts rows as opaque records and took a quarter of the time of
    making a wardrobe garment."""
    faces = np.asarray(faces, dtype=np.int64)
    edges = np.sort(trimesh.geometry.faces_to_edges(faces), axis=1)
    n = int(faces.max()) + 1 if len(faces) else 1
    keys, counts = np.unique(edges[:, 0] * n + edges[:, 1], return_counts=True)
    return np.stack([keys // n, keys % n], axis=1), counts


def boundary_edges(faces) -> np.ndarray:
    """(E, 2) vertex pairs of the edges used by one face only."""
    unique, counts = unique_edges(faces)
    return unique[counts == 1]


def boundary_loops(faces) -> list:
    """Vertex-index lists of each boundary loop (edges used by one face), as connected components."""
    boundary = boundary_edges(faces)
    if len(boundary) == 0:
        return []
    components = trimesh.graph.connected_components(boundary, min_len=2)
    return [np.asarray(c) for c in components]


def euler_characteristic(vertices, faces) -> int:
    edges, _ = unique_edges(faces)
    return int(len(np.unique(faces)) - len(edges) + len(faces))


def shell_genus(vertices, faces) -> int:
    """Genus of the largest piece: the thin closed shell around an open surface with L boundary loops has L - 1."""
    vertices, faces = largest_component(vertices, faces)
    return (2 - euler_characteristic(vertices, faces)) // 2


def taubin_smooth(vertices, faces, iterations=6, keep_boundary=True):
    """Non-shrinking smoothing; boundary vertices stay where the cut put them (on their isolines)."""
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    trimesh.smoothing.filter_taubin(mesh, lamb=0.5, nu=0.53, iterations=iterations)
    smoothed = np.asarray(mesh.vertices).copy()
    if keep_boundary:
        for loop in boundary_loops(faces):
            smoothed[loop] = vertices[loop]
    return smoothed, faces


def weld_slivers(vertices, faces, tolerance=5e-4):
    """Merge vertices closer than `tolerance` (metres) and drop the triangles that collapse: a cut passing
    next to a vertex leaves needle triangles that smoothing could fold."""
    import open3d as o3d

    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices), o3d.utility.Vector3iVector(faces))
    mesh.merge_close_vertices(tolerance)
    mesh.remove_degenerate_triangles()
    mesh.remove_duplicated_triangles()
    mesh.remove_non_manifold_edges()
    mesh.remove_unreferenced_vertices()
    return np.asarray(mesh.vertices), np.asarray(mesh.triangles, dtype=np.int64)


def face_components(faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """(F,) component label of each face, faces joined through shared vertices."""
    rows = np.repeat(faces[:, 0], 2)
    cols = faces[:, 1:].ravel()
    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(n_vertices, n_vertices))
    return connected_components(graph, directed=False)[1][faces[:, 0]]
