"""Preview pictures without a display or GPU: orthographic ray casting of meshes (trimesh + Embree) and
z-buffered splats for point clouds, shaded with a fixed light. Canonical frame in (y up, facing +z).

Used for every PNG the tool writes (body previews, contact sheets, fit previews), so that what a user
looks at is produced the same way everywhere and renders identically on any machine.
"""
from dataclasses import dataclass

import numpy as np
import trimesh
from PIL import Image, ImageDraw

from .garment_classes import IGNORE_LABEL

# Colours per garment class and skin, also used for labelled scans (index = label value).
PALETTE = {
    "skin": (226, 186, 160),
    "upper": (70, 110, 190),
    "pants": (60, 64, 80),
    "skirt": (150, 80, 160),
    "shoes": (120, 76, 46),
    "hair": (80, 52, 36),
    "body": (200, 200, 205),
    "scan": (190, 190, 190),
}
LABEL_COLORS = np.array(
    [PALETTE["skin"], PALETTE["upper"], PALETTE["pants"], PALETTE["skirt"], PALETTE["shoes"], PALETTE["hair"]],
    dtype=np.uint8,
)


def label_colors(labels: np.ndarray) -> np.ndarray:
    """Per-vertex colours (N, 3) of scan labels; ignored vertices (255: a pedestal, noise) in the scan grey."""
    colors = LABEL_COLORS[np.minimum(labels, len(LABEL_COLORS) - 1)]
    colors[labels == IGNORE_LABEL] = PALETTE["scan"]
    return colors


VIEWS = {  # view name -> direction the camera looks along
    "front": np.array([0.0, 0.0, -1.0]),
    "back": np.array([0.0, 0.0, 1.0]),
    "side": np.array([-1.0, 0.0, 0.0]),
    "left": np.array([-1.0, 0.0, 0.0]),
    "right": np.array([1.0, 0.0, 0.0]),
    "top": np.array([0.0, -1.0, 0.0]),
}


@dataclass
class Drawable:
    """A mesh (faces given) or point cloud (faces None) with one colour or per-vertex colours (N, 3) uint8."""

    vertices: np.ndarray
    faces: np.ndarray | None = None
    color: tuple = PALETTE["body"]
    vertex_colors: np.ndarray | None = None
    point_radius_px: float = 1.5


def _camera_axes(direction):
    up = np.array([0.0, 1.0, 0.0]) if abs(direction[1]) < 0.9 else np.array([0.0, 0.0, -1.0])
    right = np.cross(direction, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, direction)
    return right, up


def _bounds(drawables):
    points = np.concatenate([np.asarray(d.vertices, float).reshape(-1, 3) for d in drawables])
    return points.min(0), points.max(0)


def render(drawables, view="front", height=480, bounds=None, background=(255, 255, 255), margin=0.04):
    """RGB image (H, W, 3) uint8 of the drawables seen orthographically from `view`.

    bounds: optional (lo, hi) corners to frame, so several images share one scale.
    """
    return render_views(drawables, (view,), height, bounds, background, margin)[0]


def render_views(drawables, views, height=480, bounds=None, background=(255, 255, 255), margin=0.04):
    """`render` of the same drawables from each of `views`. The meshes are joined, and their ray-casting
    structure and normals built, once for all views: the larger part of one view's time."""
    drawables = [d for d in drawables if len(d.vertices)]
    meshes = [d for d in drawables if d.faces is not None and len(d.faces)]
    clouds = [d for d in drawables if d.faces is None or not len(d.faces)]
    scene = _joined_meshes(meshes) if meshes else None
    lo, hi = bounds if bounds is not None else _bounds(drawables)
    return [_render_view(scene, clouds, view, height, lo, hi, background, margin) for view in views]


def _render_view(scene, clouds, view, height, lo, hi, background, margin):
    direction = VIEWS[view]
    right, up = _camera_axes(direction)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    centre = (lo + hi) / 2.0
    extent_r = np.ptp(corners @ right) * (1 + 2 * margin) + 1e-6
    extent_u = np.ptp(corners @ up) * (1 + 2 * margin) + 1e-6
    width = max(16, int(round(height * extent_r / extent_u)))
    scale = height / extent_u  # pixels per metre
    depth_range = np.ptp(corners @ direction) + 1.0

    image = np.empty((height, width, 3), dtype=np.float32)
    image[:] = background
    zbuffer = np.full((height, width), np.inf)
    light = -direction + 0.6 * up + 0.3 * right
    light /= np.linalg.norm(light)

    if scene is not None:
        _cast_meshes(*scene, image, zbuffer, centre, right, up, direction, scale, depth_range, light)
    for cloud in clouds:
        _splat_points(cloud, image, zbuffer, centre, right, up, direction, scale, light)
    return np.clip(image, 0, 255).astype(np.uint8)


def _joined_meshes(meshes):
    """(one trimesh of all the meshes, per-vertex colours (V, 3)); trimesh caches its ray casting and normals."""
    vertex_list, face_list, colour_list = [], [], []
    offset = 0
    for d in meshes:
        v = np.asarray(d.vertices, float)
        vertex_list.append(v)
        face_list.append(np.asarray(d.faces) + offset)
        if d.vertex_colors is not None:
            colour_list.append(np.asarray(d.vertex_colors, np.float32)[:, :3])
        else:
            colour_list.append(np.tile(np.asarray(d.color, np.float32), (len(v), 1)))
        offset += len(v)
    mesh = trimesh.Trimesh(np.concatenate(vertex_list), np.concatenate(face_list), process=False)
    return mesh, np.concatenate(colour_list)


def _cast_meshes(mesh, colours, image, zbuffer, centre, right, up, direction, scale, depth_range, light):
    height, width = zbuffer.shape
    jj, ii = np.meshgrid(np.arange(width), np.arange(height))
    u = (jj + 0.5 - width / 2.0) / scale
    v = (height / 2.0 - (ii + 0.5)) / scale
    origins = centre + u.reshape(-1, 1) * right + v.reshape(-1, 1) * up - direction * depth_range
    directions = np.tile(direction, (len(origins), 1))
    tri, ray, loc = mesh.ray.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    if len(tri) == 0:
        return
    bary = trimesh.triangles.points_to_barycentric(mesh.triangles[tri], loc)
    corner_normals = mesh.vertex_normals[mesh.faces[tri]]
    normals = (corner_normals * bary[..., None]).sum(1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True) + 1e-12
    facing = normals @ direction
    inside = facing > 0  # the inner side of an open surface: darker
    normals[inside] *= -1
    shade = 0.35 + 0.65 * np.clip(normals @ light, 0, 1)
    shade[inside] *= 0.6
    colour = (colours[mesh.faces[tri]] * bary[..., None]).sum(1) * shade[:, None]
    depth = (loc - centre) @ direction
    rows, cols = ray // width, ray % width
    image[rows, cols] = colour
    zbuffer[rows, cols] = depth


def _splat_points(cloud, image, zbuffer, centre, right, up, direction, scale, light):
    height, width = zbuffer.shape
    points = np.asarray(cloud.vertices, float)
    rel = points - centre
    cols = (rel @ right) * scale + width / 2.0
    rows = height / 2.0 - (rel @ up) * scale
    depth = rel @ direction
    if cloud.vertex_colors is not None:
        colour = np.asarray(cloud.vertex_colors, np.float32)[:, :3]
    else:
        colour = np.tile(np.asarray(cloud.color, np.float32), (len(points), 1))
    # Depth cue in place of normals: nearer points brighter.
    span = np.ptp(depth) + 1e-9
    colour = colour * (0.55 + 0.45 * (1 - (depth - depth.min()) / span))[:, None]
    r = max(0, int(np.ceil(cloud.point_radius_px)) - 1)
    order = np.argsort(-depth)  # far first, so near points overwrite
    for dr in range(-r, r + 1):
        for dc in range(-r, r + 1):
            rr = np.floor(rows[order]).astype(int) + dr
            cc = np.floor(cols[order]).astype(int) + dc
            ok = (rr >= 0) & (rr < height) & (cc >= 0) & (cc < width)
            rr, cc, dd, col = rr[ok], cc[ok], depth[order][ok], colour[order][ok]
            nearer = dd < zbuffer[rr, cc]
            image[rr[nearer], cc[nearer]] = col[nearer]
            zbuffer[rr[nearer], cc[nearer]] = dd[nearer]


def hstack(images, gap=8, background=(255, 255, 255)):
    """Images side by side, bottom-aligned, on one canvas."""
    height = max(im.shape[0] for im in images)
    width = sum(im.shape[1] for im in images) + gap * (len(images) - 1)
    canvas = np.empty((height, width, 3), np.uint8)
    canvas[:] = background
    x = 0
    for im in images:
        canvas[height - im.shape[0] :, x : x + im.shape[1]] = im
        x += im.shape[1] + gap
    return canvas


def contact_sheet(tiles, columns, captions=None, tile_height=None, background=(255, 255, 255)):
    """A grid of images (each resized to one height) with an optional caption under each."""
    if tile_height is None:
        tile_height = max(t.shape[0] for t in tiles)
    resized = []
    for t in tiles:
        w = max(1, int(round(t.shape[1] * tile_height / t.shape[0])))
        resized.append(np.asarray(Image.fromarray(t).resize((w, tile_height), Image.LANCZOS)))
    tile_width = max(t.shape[1] for t in resized)
    caption_h = 16 if captions else 0
    rows = (len(resized) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * tile_width, rows * (tile_height + caption_h)), background)
    draw = ImageDraw.Draw(sheet)
    for k, t in enumerate(resized):
        r, c = divmod(k, columns)
        x = c * tile_width + (tile_width - t.shape[1]) // 2
        y = r * (tile_height + caption_h)
        sheet.paste(Image.fromarray(t), (x, y))
        if captions:
            draw.text((c * tile_width + 4, y + tile_height + 2), str(captions[k])[:40], fill=(0, 0, 0))
    return np.asarray(sheet)


def save_png(path, image):
    Image.fromarray(np.asarray(image, np.uint8)).save(path)


def heat_colors(values, vmax):
    """Per-item colours (N, 3) uint8 from blue (0) through yellow to red (>= vmax)."""
    t = np.clip(np.asarray(values, float) / max(vmax, 1e-12), 0, 1)
    stops = np.array([[40, 70, 200], [90, 200, 120], [250, 220, 60], [220, 40, 30]], float)
    pos = t * (len(stops) - 1)
    k = np.minimum(pos.astype(int), len(stops) - 2)
    f = (pos - k)[:, None]
    return (stops[k] * (1 - f) + stops[k + 1] * f).astype(np.uint8)
