"""Preview pictures without a display or GPU: orthographic ray casting of meshes (trimesh + Embree) and
z-buffered splats for point clouds, shaded with a fixed light. Canonical frame in (y up, facing +z).

Used for every PNG the tool writes (body previews, contact sheets, fit previews), so that what a user
looks at is produced the same way everywhere and renders identically on any machine.
"""
from dataclasses import dataclass
from typing import NamedTuple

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


class Scene:
    """Drawables made ready to be drawn many times: their meshes joined into one, with its ray casting (trimesh's
    Embree scene, built for the first picture), vertex normals and colours, which take longer than a picture.
    Give it to `render`, `render_views` or `render_turns` in place of the drawables to draw them again."""

    def __init__(self, drawables):
        self.drawables = [d for d in drawables if len(d.vertices)]
        self.meshes = _MeshScene.of(self.drawables)
        self.clouds = [d for d in self.drawables if not _is_mesh(d)]

    @classmethod
    def of(cls, drawables) -> "Scene":
        """`drawables` where they are a Scene already, else their Scene."""
        return drawables if isinstance(drawables, cls) else cls(drawables)

    def bounds(self):
        """(lo (3,), hi (3,)): the corners of the box around every drawable's vertices."""
        return _bounds(self.drawables)


def render(drawables, view="front", height=480, bounds=None, background=(255, 255, 255), margin=0.04):
    """RGB image (H, W, 3) uint8 of the drawables (or their `Scene`) seen orthographically from `view`.

    bounds: optional (lo, hi) corners to frame, so several images share one scale.
    """
    return render_views(drawables, (view,), height, bounds, background, margin)[0]


def render_views(drawables, views, height=480, bounds=None, background=(255, 255, 255), margin=0.04):
    """`render` of the same drawables from each of `views`. The meshes are joined, and their ray-casting
    structure and normals built, once for all views (once for all calls given one `Scene`): the larger part
    of one view's time."""
    scene = Scene.of(drawables)
    lo, hi = bounds if bounds is not None else scene.bounds()
    return [_render_camera(scene, _Camera.framing(VIEWS[view], height, lo, hi, margin), background)
            for view in views]


def render_turns(drawables, rotations, pivot, view="front", height=480, bounds=None, background=(255, 255, 255),
                 margin=0.04):
    """`render(turned, view, height, bounds)` of the drawables (or their `Scene`) turned by each of `rotations`
    (K, 3, 3) about `pivot` (3,): K images of one size. bounds: the (lo, hi) box to frame, the same for every
    turn (default: the unturned drawables'). The camera and light are turned the other way instead of the
    drawables, so one ray-casting structure serves every turn; the pictures equal those of the turned
    drawables up to float rounding (a pixel here and there where a ray grazes an edge)."""
    scene = Scene.of(drawables)
    lo, hi = bounds if bounds is not None else scene.bounds()
    camera = _Camera.framing(VIEWS[view], height, lo, hi, margin)
    pivot = np.asarray(pivot, float)
    return [_render_camera(scene, camera.turned_back(np.asarray(rotation, float), pivot), background)
            for rotation in rotations]


class _Camera(NamedTuple):
    """An orthographic camera and its light (vectors (3,) in the drawables' frame)."""

    centre: np.ndarray  # the picture's middle, in the framed box's middle
    right: np.ndarray  # unit vectors along the picture's rows, up its columns, and into it
    up: np.ndarray
    direction: np.ndarray
    light: np.ndarray  # unit vector towards the light
    scale: float  # pixels per metre
    depth_range: float  # metres in front of `centre` the rays start
    height: int
    width: int

    @classmethod
    def framing(cls, direction, height, lo, hi, margin) -> "_Camera":
        """The camera looking along `direction` that frames the box (lo, hi) `height` pixels high."""
        right, up = _camera_axes(direction)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        extent_r = np.ptp(corners @ right) * (1 + 2 * margin) + 1e-6
        extent_u = np.ptp(corners @ up) * (1 + 2 * margin) + 1e-6
        light = -direction + 0.6 * up + 0.3 * right
        return cls(centre=(lo + hi) / 2.0, right=right, up=up, direction=direction,
                   light=light / np.linalg.norm(light), scale=height / extent_u,
                   depth_range=np.ptp(corners @ direction) + 1.0, height=height,
                   width=max(16, int(round(height * extent_r / extent_u))))

    def turned_back(self, rotation, pivot) -> "_Camera":
        """This camera where drawables turned by `rotation` (3, 3) about `pivot` (3,) are not turned: what it
        shows of them unturned is what it showed of them turned."""
        back = rotation.T
        return self._replace(centre=pivot + back @ (self.centre - pivot), right=back @ self.right,
                             up=back @ self.up, direction=back @ self.direction, light=back @ self.light)


def _render_camera(scene, camera, background):
    image = np.empty((camera.height, camera.width, 3), dtype=np.float32)
    image[:] = background
    zbuffer = np.full((camera.height, camera.width), np.inf)
    if scene.meshes is not None:
        _cast_meshes(scene.meshes, image, zbuffer, camera)
    for cloud in scene.clouds:
        _splat_points(cloud, image, zbuffer, camera)
    return np.clip(image, 0, 255).astype(np.uint8)


def _is_mesh(drawable) -> bool:
    return drawable.faces is not None and len(drawable.faces) > 0


class _MeshScene:
    """The meshes of some drawables joined into one trimesh, with what every view of them reads, taken once:
    its ray casting (trimesh's Embree scene, built on the first view's rays), vertex normals, faces,
    triangles and per-vertex colours (V, 3) float32."""

    def __init__(self, meshes):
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
        self.mesh = trimesh.Trimesh(np.concatenate(vertex_list), np.concatenate(face_list), process=False)
        self.colours = np.concatenate(colour_list)
        # Plain arrays: trimesh checks its cache by hashing the mesh on every read of a cached property.
        self.vertices = np.asarray(self.mesh.vertices).view(np.ndarray)
        self.faces = np.asarray(self.mesh.faces).view(np.ndarray)
        self.triangles = np.asarray(self.mesh.triangles).view(np.ndarray)
        self.vertex_normals = np.asarray(self.mesh.vertex_normals).view(np.ndarray)

    @classmethod
    def of(cls, drawables):
        """The scene of the drawables' meshes, or None where there are none."""
        meshes = [d for d in drawables if _is_mesh(d)]
        return cls(meshes) if meshes else None


def _cast_meshes(scene, image, zbuffer, camera):
    height, width = zbuffer.shape
    centre, right, up, direction, scale = camera.centre, camera.right, camera.up, camera.direction, camera.scale
    jj, ii = np.meshgrid(np.arange(width), np.arange(height))
    u = (jj + 0.5 - width / 2.0) / scale
    v = (height / 2.0 - (ii + 0.5)) / scale
    # Only the rays that can hit: those within a pixel of the box the meshes' vertices project into.
    rel = scene.vertices - centre
    cols, rows = (rel @ right) * scale + width / 2.0, height / 2.0 - (rel @ up) * scale
    ii0, ii1 = max(0, int(np.floor(rows.min())) - 1), min(height, int(np.ceil(rows.max())) + 2)
    jj0, jj1 = max(0, int(np.floor(cols.min())) - 1), min(width, int(np.ceil(cols.max())) + 2)
    if ii0 >= ii1 or jj0 >= jj1:
        return
    u, v = u[ii0:ii1, jj0:jj1], v[ii0:ii1, jj0:jj1]
    pixels = (ii[ii0:ii1, jj0:jj1] * width + jj[ii0:ii1, jj0:jj1]).reshape(-1)
    origins = centre + u.reshape(-1, 1) * right + v.reshape(-1, 1) * up - direction * camera.depth_range
    directions = np.tile(direction, (len(origins), 1))
    tri, ray, loc = scene.mesh.ray.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    if len(tri) == 0:
        return
    faces = scene.faces[tri]
    bary = trimesh.triangles.points_to_barycentric(scene.triangles[tri], loc)
    normals = (scene.vertex_normals[faces] * bary[..., None]).sum(1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True) + 1e-12
    facing = normals @ direction
    inside = facing > 0  # the inner side of an open surface: darker
    normals[inside] *= -1
    shade = 0.35 + 0.65 * np.clip(normals @ camera.light, 0, 1)
    shade[inside] *= 0.6
    colour = (scene.colours[faces] * bary[..., None]).sum(1) * shade[:, None]
    depth = (loc - centre) @ direction
    rows, cols = pixels[ray] // width, pixels[ray] % width
    image[rows, cols] = colour
    zbuffer[rows, cols] = depth


def _splat_points(cloud, image, zbuffer, camera):
    height, width = zbuffer.shape
    centre, right, up, direction, scale = camera.centre, camera.right, camera.up, camera.direction, camera.scale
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
