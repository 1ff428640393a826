"""Vertex colours from the photos: each vertex's colour is the mean of the views that see it, weighted by
how squarely they see it (the cosine between the normal and the direction to the camera). A view sees a
vertex when it is in front of the camera, inside the image, facing it and not hidden by the mesh
(a ray from the vertex to the camera centre; Embree through trimesh)."""
import numpy as np
import trimesh
from scipy import ndimage
from scipy.spatial import cKDTree

MIN_COSINE = 0.2  # grazing views smear colour across the surface
RAY_OFFSET = 0.003  # world units: rays start this far out along the normal, off the surface they leave


def vertex_colours(vertices: np.ndarray, faces: np.ndarray, views, images) -> tuple:
    """(colours (V, 3) uint8, seen (V,) bool) of a mesh in the views' world frame; unseen vertices take the
    colour of the nearest seen one (none seen: mid grey). images: per view (H, W, 3) uint8."""
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    normals = np.asarray(mesh.vertex_normals)
    intersector = mesh.ray
    total = np.zeros((len(vertices), 3))
    weight = np.zeros(len(vertices))
    for view, image in zip(views, images):
        to_camera = view.center - vertices
        distance = np.linalg.norm(to_camera, axis=1)
        direction = to_camera / np.maximum(distance, 1e-9)[:, None]
        cosine = (normals * direction).sum(1)
        pixels, depth = view.project(vertices)
        height, width = image.shape[:2]
        candidate = (cosine > MIN_COSINE) & (depth > 0) & (pixels[:, 0] >= 0) & (pixels[:, 1] >= 0) & \
                    (pixels[:, 0] < width - 1) & (pixels[:, 1] < height - 1)
        index = np.flatnonzero(candidate)
        if len(index) == 0:
            continue
        origins = vertices[index] + RAY_OFFSET * normals[index]
        hidden = intersector.intersects_any(origins, direction[index])
        index = index[~hidden]
        total[index] += cosine[index, None] * _bilinear(image, pixels[index])
        weight[index] += cosine[index]
    seen = weight > 0
    colours = np.full((len(vertices), 3), 128.0)
    colours[seen] = total[seen] / weight[seen, None]
    if seen.any() and not seen.all():
        _, nearest = cKDTree(vertices[seen]).query(vertices[~seen], workers=-1)
        colours[~seen] = colours[seen][nearest]
    return np.clip(np.rint(colours), 0, 255).astype(np.uint8), seen


def _bilinear(image: np.ndarray, pixels: np.ndarray) -> np.ndarray:
    """Colours (N, 3) float at pixel positions (N, 2) (x right, y down; pixel centres at integer + 0.5)."""
    coordinates = np.stack([pixels[:, 1] - 0.5, pixels[:, 0] - 0.5])  # (row, column) of pixel centres
    return np.stack([ndimage.map_coordinates(image[..., c].astype(np.float64), coordinates, order=1, mode="nearest")
                     for c in range(image.shape[2])], 1)
