"""A synthetic SMPL-format model file: random small arrays with SMPL's names and shapes (never a real file)."""
import numpy as np

# A rough T-posed skeleton in SMPL joint order (metres, y up, facing +z).
JOINTS = np.array(
    [
        [0, 0, 0], [0.09, -0.08, 0], [-0.09, -0.08, 0], [0, 0.1, 0], [0.1, -0.48, 0], [-0.1, -0.48, 0],
        [0, 0.23, 0], [0.1, -0.88, -0.02], [-0.1, -0.88, -0.02], [0, 0.28, 0], [0.11, -0.94, 0.1],
        [-0.11, -0.94, 0.1], [0, 0.45, 0], [0.07, 0.38, 0], [-0.07, 0.38, 0], [0, 0.55, 0.02],
        [0.18, 0.41, 0], [-0.18, 0.41, 0], [0.44, 0.41, 0], [-0.44, 0.41, 0], [0.69, 0.41, 0],
        [-0.69, 0.41, 0], [0.78, 0.41, 0], [-0.78, 0.41, 0],
    ]
)
PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21]


def synthetic_smpl_arrays(vertices_per_joint=24, seed=0):
    import trimesh

    rng = np.random.default_rng(seed)
    verts, faces, weights = [], [], []
    for j, centre in enumerate(JOINTS):
        cloud = trimesh.creation.icosphere(subdivisions=1, radius=0.04).vertices[:vertices_per_joint]
        hull = trimesh.convex.convex_hull(cloud)
        faces.append(hull.faces + sum(len(v) for v in verts))
        verts.append(hull.vertices + centre)
        w = np.zeros((len(hull.vertices), 24))
        w[:, j] = 1.0
        weights.append(w)
    v_template = np.concatenate(verts)
    n = len(v_template)
    weights = np.concatenate(weights)
    j_regressor = (weights / weights.sum(0)).T
    kintree = np.array([[4294967295] + PARENTS[1:], list(range(24))], dtype=np.int64)
    return {
        "v_template": v_template,
        "shapedirs": 0.01 * rng.standard_normal((n, 3, 10)),
        "posedirs": 0.001 * rng.standard_normal((n, 3, 207)),
        "J_regressor": j_regressor,
        "weights": weights,
        "kintree_table": kintree,
        "f": np.concatenate(faces).astype(np.int64),
    }
