"""Synthetic photo sets: a dressed synthetic person photographed with a phone by a friend walking around them.

Test and benchmark data for the photos -> cameras -> scan -> fit path. A labelled synthetic scan
(`scans.make_scan`, no noise, no holes) stands on an infinite textured floor inside a textured cylinder
wall and is rendered by ray casting (Open3D's Embree scene, CPU) with perspective pinhole cameras on
1-3 rings around it. Every surface is coloured by a procedural 3D value noise evaluated at the ray's hit
point, so that the texture is painted on the surface (the same in every view) and SIFT finds many
features; the octaves finer than a pixel's footprint are faded out, so the texture does not alias.

Frames and conventions:
    world:  the scan's canonical frame (metres, y up, the person faces +z); the floor is y = floor_y.
    camera: OpenCV / COLMAP (x right, y down, z forward); x_cam = R @ X + t, centre C = -R^T t.
    pixels: pixel (row i, column j) covers [j, j+1] x [i, i+1]; its ray goes through (j + 0.5, i + 0.5),
            as in COLMAP; the principal point is the image centre (W / 2, H / 2). No distortion.

Folder of one set (`write_photo_set`):
    images/view_000.jpg ...    the photos (JPEG, EXIF Make, Model, FocalLength, FocalLengthIn35mmFilm)
    truth/cameras.json         image size, floor, subject height, per view K, R, t, centre
    truth/masks/view_000.png   0/255: the pixel centre's ray hits the person
    truth/labels/view_000.png  the hit surface's label (0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair), 255 none
    truth/scan/                the rendered person: `write_scan_folder` (scan.ply, truth.npz, outfit.json)
"""
import colorsys
import json
import os
from dataclasses import dataclass, field
from fractions import Fraction
from typing import NamedTuple

import numpy as np
import open3d as o3d
import trimesh
from PIL import Image, TiffImagePlugin

from ..garment_classes import IGNORE_LABEL, LABELS
from ..render import PALETTE
from . import scans
from .noise import ValueNoise
from .scan_folder import write_scan_folder

FULL_FRAME_DIAGONAL_MM = 43.27  # of a 36 x 24 mm frame: what "35 mm-equivalent" focal lengths refer to
SENSOR_DIAGONAL_MM = 7.0  # a phone's main camera (1/2.55"): only for the EXIF FocalLength in mm
FRAME_NOTE = "canonical: metres, y up, person faces +z; floor at y=floor_y"
EXIF_MAKE, EXIF_MODEL = "smplicit-fit", "synthetic"
_TAG_MAKE, _TAG_MODEL, _TAG_EXIF_IFD = 0x010F, 0x0110, 0x8769
_TAG_FOCAL_LENGTH, _TAG_FOCAL_35MM = 0x920A, 0xA405
LIGHT = np.array([0.25, 1.0, 0.8], np.float32) / np.linalg.norm([0.25, 1.0, 0.8])  # towards the light: above-front
AMBIENT = 0.38


@dataclass
class PhotoOptions:
    """How a photo set is taken.

    views: photos in all, split evenly over `rings` (1-3) rings around the person.
    long_side: pixels of the image's long side; portrait 3:4 (1152: 864 x 1152, about 1 MP).
    focal_35mm: the one focal length of every view, 35 mm-equivalent (26: a phone's main camera);
        f_px = focal_35mm / 43.27 * image diagonal in pixels.
    distance: metres from the camera to the person's vertical axis, (min, max).
    ring_heights: camera heights above the floor, metres, (lowest, highest ring); one ring lies in the
        middle part of that range.
    wall_radius: metres, the background cylinder around the person.
    scan: the person's scan (`scans.make_scan`).
    """

    views: int = 24
    rings: int = 1
    long_side: int = 1152
    focal_35mm: int = 26
    distance: tuple = (2.2, 3.0)
    ring_heights: tuple = (1.0, 1.7)
    azimuth_jitter: float = 0.15  # share of the angle between neighbouring views
    height_jitter: float = 0.04  # metres
    distance_jitter: float = 0.12  # metres
    target_jitter: float = 0.04  # metres, of the point looked at (near the person's mid height)
    roll_jitter_deg: float = 1.5  # the phone is not held perfectly level
    wall_radius: float = 4.5
    scan: scans.ScanOptions = field(default_factory=lambda: scans.ScanOptions(noise=0.0, holes=0))

    def __post_init__(self):
        if not 1 <= self.rings <= 3:
            raise ValueError(f"rings must be 1, 2 or 3, got {self.rings}")
        if self.views < 3 * self.rings:
            raise ValueError(f"views must be at least 3 per ring, got {self.views} for {self.rings} ring(s)")
        if not 64 <= self.long_side <= 4096:
            raise ValueError(f"long_side must be 64-4096 pixels, got {self.long_side}")
        if not 0 < self.distance[0] <= self.distance[1] < self.wall_radius:
            raise ValueError(f"distance must be 0 < min <= max < wall_radius, got {self.distance}")

    @property
    def image_size(self) -> tuple:
        """(width, height) in pixels: portrait 3:4, the width even."""
        return 2 * int(round(self.long_side * 3 / 8)), int(self.long_side)


class Camera(NamedTuple):
    """A pinhole camera, OpenCV / COLMAP convention: x_cam = R @ X + t, pixel ~ K @ x_cam.

    K: (3, 3) intrinsics, pixels. R: (3, 3) rotation world -> camera. t: (3,) metres.
    """

    K: np.ndarray
    R: np.ndarray
    t: np.ndarray

    @property
    def center(self) -> np.ndarray:
        """(3,) the camera centre in the world frame, metres: C = -R^T t."""
        return -self.R.T @ self.t

    def project(self, points: np.ndarray) -> tuple:
        """Pixel coordinates (N, 2) (x right, y down; pixel centres at +0.5) and depths (N,) of world points (N, 3)."""
        cam = np.asarray(points, float) @ self.R.T + self.t
        uv = cam @ self.K.T
        return uv[:, :2] / uv[:, 2:], cam[:, 2]


@dataclass
class PhotoSet:
    """The rendered photos of one person and their ground truth.

    images: (H, W, 3) uint8 per view. masks: (H, W) bool per view, the person. labels: (H, W) uint8 per view,
    the label of the person's surface hit (255 elsewhere). cameras: a Camera per view.
    floor_y: metres, the floor's height in the world (canonical) frame. subject_height: metres, top of the head
    minus the floor. focal_35mm: the 35 mm-equivalent focal length written to the EXIF.
    """

    width: int
    height: int
    images: list
    masks: list
    labels: list
    cameras: list
    floor_y: float
    subject_height: float
    focal_35mm: int


class Stage(NamedTuple):
    """Where the person stands, world frame: the floor is the plane y = floor_y (metres); the wall is a vertical
    cylinder of wall_radius metres about the vertical line through x, z = axis (2,)."""

    floor_y: float
    axis: np.ndarray
    wall_radius: float


def focal_pixels(width: int, height: int, focal_35mm: float) -> float:
    """The focal length in pixels of a 35 mm-equivalent focal length: f35 / 43.27 * the image diagonal."""
    return float(focal_35mm) / FULL_FRAME_DIAGONAL_MM * float(np.hypot(width, height))


def intrinsics(width: int, height: int, focal_35mm: float) -> np.ndarray:
    """K (3, 3): square pixels, principal point at the image centre (W / 2, H / 2), no skew."""
    f = focal_pixels(width, height, focal_35mm)
    return np.array([[f, 0.0, width / 2.0], [0.0, f, height / 2.0], [0.0, 0.0, 1.0]])


def look_at(center, target, roll: float = 0.0) -> tuple:
    """(R (3, 3), t (3,)) of a camera at `center` looking at `target` (world, y up), turned by `roll` radians
    about its viewing axis; image up is world up when roll is 0."""
    center, target = np.asarray(center, float), np.asarray(target, float)
    forward = target - center
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    c, s = np.cos(roll), np.sin(roll)
    right, down = c * right + s * down, -s * right + c * down
    R = np.stack([right, down, forward])
    return R, -R @ center


def ring_cameras(vertices: np.ndarray, options: PhotoOptions, rng: np.random.Generator) -> list:
    """Cameras on rings around the person (vertices (N, 3), world frame), evenly spread in azimuth with jitter.

    Each looks at a point near the person's mid height; a camera that would cut off part of the person
    (a 3% margin) steps back 5 cm at a time until all of them is in view."""
    width, height = options.image_size
    K = intrinsics(width, height, options.focal_35mm)
    lo, hi = vertices.min(0), vertices.max(0)
    middle = np.array([(lo[0] + hi[0]) / 2, lo[1] + (hi[1] - lo[1]) / 2, (lo[2] + hi[2]) / 2])
    h_lo, h_hi = options.ring_heights
    if options.rings == 1:
        heights = [rng.uniform(h_lo + 0.35 * (h_hi - h_lo), h_hi - 0.15 * (h_hi - h_lo))]
    else:
        heights = list(np.linspace(h_lo, h_hi, options.rings))
    counts = [options.views // options.rings + (r < options.views % options.rings) for r in range(options.rings)]
    phase = rng.uniform(0, 2 * np.pi)
    d_lo, d_hi = options.distance
    margin = 0.03 * np.array([width, height])
    cameras = []
    for ring, (ring_height, count) in enumerate(zip(heights, counts)):
        step = 2 * np.pi / count
        ring_distance = rng.uniform(d_lo + 0.05 * (d_hi - d_lo), d_lo + 0.45 * (d_hi - d_lo))
        for k in range(count):
            azimuth = phase + (k + 0.5 * ring) * step + rng.uniform(-1, 1) * options.azimuth_jitter * step
            distance = float(np.clip(ring_distance + rng.uniform(-1, 1) * options.distance_jitter, d_lo, d_hi))
            camera_y = lo[1] + ring_height + rng.uniform(-1, 1) * options.height_jitter
            target = middle + rng.uniform(-1, 1, 3) * options.target_jitter
            roll = np.deg2rad(rng.normal(0, options.roll_jitter_deg))
            while True:
                center = np.array([middle[0] + distance * np.sin(azimuth), camera_y,
                                   middle[2] + distance * np.cos(azimuth)])
                R, t = look_at(center, target, roll)
                camera = Camera(K, R, t)
                uv, _ = camera.project(vertices)
                inside = (uv.min(0) >= margin).all() and (uv.max(0) <= np.array([width, height]) - margin).all()
                if inside or distance > options.wall_radius - 0.5:
                    break
                distance += 0.05
            cameras.append(camera)
    return cameras


def pixel_rays(camera: Camera, width: int, height: int, rows=None, cols=None) -> np.ndarray:
    """Unit ray directions (len(rows), len(cols), 3) float32, world frame, through the pixel centres."""
    rows = np.arange(height) if rows is None else rows
    cols = np.arange(width) if cols is None else cols
    K = camera.K
    x = ((cols + 0.5 - K[0, 2]) / K[0, 0]).astype(np.float32)
    y = ((rows + 0.5 - K[1, 2]) / K[1, 1]).astype(np.float32)
    cam = np.empty((len(rows), len(cols), 3), np.float32)
    cam[..., 0] = x[None, :]
    cam[..., 1] = y[:, None]
    cam[..., 2] = 1.0
    directions = cam @ camera.R.astype(np.float32)  # d_world = R^T d_cam, for row vectors
    directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    return directions


SUBJECT_CELLS = (0.05, 0.025, 0.0125, 0.006)  # metres: the texture's features are ~5 mm to 5 cm
SUBJECT_MIX_CELLS = (0.09, 0.045)
FLOOR_CELLS = (0.08, 0.04, 0.02, 0.01, 0.005)
WALL_BLOTCH_CELLS = (0.45, 0.2)
WALL_DETAIL_CELLS = (0.08, 0.04, 0.02, 0.01)
# Per label: how strongly the noise modulates the brightness, and how much of a second colour is mixed in.
TEXTURE_GAIN = {"skin": (0.07, 0.12), "upper": (0.32, 0.6), "pants": (0.3, 0.5), "skirt": (0.32, 0.6),
                "shoes": (0.28, 0.4), "hair": (0.3, 0.4)}


def _hsv_jitter(rgb, rng, hue, saturation, value) -> np.ndarray:
    h, s, v = colorsys.rgb_to_hsv(*(np.asarray(rgb, float) / 255))
    h = (h + rng.uniform(-hue, hue)) % 1.0
    s = float(np.clip(s * rng.uniform(*saturation), 0.05, 0.95))
    v = float(np.clip(v * rng.uniform(*value), 0.3, 0.95))
    return np.array(colorsys.hsv_to_rgb(h, s, v), np.float32)


class SceneLook:
    """The colours and textures of one photo set: the person's per-label colours, the floor's tiles, the wall.

    All drawn from `rng` when made; `subject`, `floor` and `wall` give albedo (N, 3) float32 in [0, 1] at hit
    points (N, 3) metres, world frame."""

    def __init__(self, rng: np.random.Generator, stage: Stage):
        self.noise = ValueNoise(rng)
        self.wall_radius, self.axis = float(stage.wall_radius), np.asarray(stage.axis, np.float32)
        self.base = np.zeros((max(LABELS.values()) + 1, 3), np.float32)
        self.second = np.zeros_like(self.base)
        self.gain = np.zeros((len(self.base), 2), np.float32)
        for name in sorted(LABELS, key=LABELS.get):
            label = LABELS[name]
            if name == "skin":
                self.base[label] = _hsv_jitter(PALETTE["skin"], rng, 0.02, (0.7, 1.3), (0.55, 1.1))
                self.second[label] = self.base[label] * np.float32(0.85)
            else:
                self.base[label] = _hsv_jitter(PALETTE[name], rng, 0.06, (0.7, 1.3), (0.9, 1.6))
                self.second[label] = _hsv_jitter(self.base[label] * 255, rng, 0.12, (0.6, 1.2), (0.6, 1.4))
            self.gain[label] = TEXTURE_GAIN[name]
        self.tile_size = rng.uniform(0.3, 0.5)
        self.tile_colours = np.stack([_hsv_jitter(c, rng, 0.04, (0.8, 1.2), (0.9, 1.1))
                                      for c in ((200, 180, 150), (120, 130, 140))])
        self.wall_colours = np.stack([_hsv_jitter(c, rng, 0.5, (0.5, 1.0), (0.8, 1.2))
                                      for c in ((160, 170, 190), (190, 150, 120), (90, 110, 100))])

    def subject(self, points, labels, footprint) -> np.ndarray:
        """Albedo of the person at points (N, 3) with labels (N,) uint8, footprints (N,) metres."""
        detail = self.noise.fbm(points, SUBJECT_CELLS, footprint, first=0)
        mix = self.noise.fbm(points, SUBJECT_MIX_CELLS, footprint, first=4)
        gain, mix_gain = self.gain[labels, 0], self.gain[labels, 1]
        share = np.clip(0.5 + 0.35 * mix, 0, 1) * mix_gain
        colour = self.base[labels] + (self.second[labels] - self.base[labels]) * share[:, None]
        return colour * np.clip(1 + gain * detail, 0.2, 1.8)[:, None]

    def floor(self, points, footprint) -> np.ndarray:
        """Albedo of the floor at points (N, 3) on it: tiles of two colours, each tile its own shade, grout, noise."""
        xz = np.ascontiguousarray(points[:, [0, 2]])
        tiles = xz / np.float32(self.tile_size)
        tile = np.floor(tiles).astype(np.int32)
        checker = (tile[:, 0] + tile[:, 1]) & 1
        colour = self.tile_colours[checker] * (0.8 + 0.4 * self.noise.hash2(tile[:, 0], tile[:, 1]))[:, None]
        detail = self.noise.fbm(xz, FLOOR_CELLS, footprint, first=6)
        colour *= np.clip(1 + 0.35 * detail, 0.2, 1.8)[:, None]
        frac = tiles - tile
        edge = np.minimum(frac, 1 - frac).min(1) * np.float32(self.tile_size)  # metres to the nearest grout line
        grout = np.clip((edge - 0.004) / np.maximum(footprint, 1e-4), 0, 1)  # an 8 mm line, its edge a pixel wide
        return colour * (0.35 + 0.65 * grout)[:, None]

    def wall(self, points, footprint) -> np.ndarray:
        """Albedo of the background wall at points (N, 3) on it: blotches of three colours, fine noise."""
        around = points[:, [0, 2]] - self.axis
        u = np.arctan2(around[:, 0], around[:, 1]) * np.float32(self.wall_radius)
        uv = np.stack([u, points[:, 1]], 1)
        period = 2 * np.pi * self.wall_radius
        a = self.noise.fbm(uv, WALL_BLOTCH_CELLS, footprint, first=12, period=period)
        b = self.noise.fbm(uv, WALL_BLOTCH_CELLS, footprint, first=14, period=period)
        detail = self.noise.fbm(uv, WALL_DETAIL_CELLS, footprint, first=16, period=period)
        wa = np.clip(0.5 + 0.4 * a, 0, 1)[:, None]
        wb = np.clip(0.5 + 0.4 * b, 0, 1)[:, None]
        c = self.wall_colours
        colour = (c[0] * (1 - wa) + c[1] * wa) * (1 - wb) + c[2] * wb
        return colour * np.clip(1 + 0.35 * detail, 0.2, 1.8)[:, None]


def _shade(albedo, normals) -> np.ndarray:
    """Lambertian with an ambient term; normals (N, 3) unit, facing the camera."""
    lambert = np.maximum(normals @ LIGHT, 0)
    return albedo * (AMBIENT + (1 - AMBIENT) * lambert)[:, None]


class _Subject:
    """The person's mesh in a ray-casting scene, with vertex normals and labels."""

    def __init__(self, scan):
        self.vertices = np.asarray(scan.vertices, np.float32)
        self.faces = np.asarray(scan.faces, np.int64)
        self.labels = np.asarray(scan.labels, np.uint8)
        mesh = trimesh.Trimesh(self.vertices, self.faces, process=False)
        self.normals = np.asarray(mesh.vertex_normals, np.float32)
        self.scene = o3d.t.geometry.RaycastingScene()
        self.scene.add_triangles(o3d.core.Tensor(self.vertices), o3d.core.Tensor(self.faces.astype(np.uint32)))

    def cast(self, origin, directions):
        """(t (M,), hit face (M,), barycentric weights (M, 3)) of rays from origin (3,) along directions (M, 3)."""
        rays = np.empty((len(directions), 6), np.float32)
        rays[:, :3] = origin
        rays[:, 3:] = directions
        hits = self.scene.cast_rays(o3d.core.Tensor(rays))
        t = hits["t_hit"].numpy()
        uv = hits["primitive_uvs"].numpy()
        weights = np.stack([1 - uv[:, 0] - uv[:, 1], uv[:, 0], uv[:, 1]], 1)
        return t, hits["primitive_ids"].numpy().astype(np.int64), weights


def _stage_hits(stage: Stage, origin, directions) -> tuple:
    """Distances (M,), (M,) along unit rays from origin (3,) (inside the wall, above the floor) along directions
    (M, 3) to the floor (inf for rays that do not go down) and to the wall."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t_floor = np.where(directions[:, 1] < 0, (np.float32(stage.floor_y) - origin[1]) / directions[:, 1], np.inf)
    o = origin[[0, 2]] - stage.axis
    dxz = directions[:, [0, 2]]
    a = np.maximum((dxz**2).sum(1), 1e-12)
    b = dxz @ o
    c = float(o @ o) - stage.wall_radius**2  # < 0: the origin is inside
    return t_floor, (-b + np.sqrt(b * b - a * c)) / a


def _floor_colour(look: SceneLook, origin, directions, t, metres_per_pixel) -> np.ndarray:
    """Shaded colour (M, 3) of the floor where rays (origin (3,), unit directions (M, 3)) meet it at distances t."""
    points = origin + t[:, None] * directions
    footprint = t * metres_per_pixel / np.maximum(np.abs(directions[:, 1]), 0.1)
    normals = np.broadcast_to(np.array([0, 1, 0], np.float32), points.shape)
    return _shade(look.floor(points, footprint), normals)


def _wall_colour(look: SceneLook, stage: Stage, origin, directions, t, metres_per_pixel) -> np.ndarray:
    """Shaded colour (M, 3) of the wall where rays (origin (3,), unit directions (M, 3)) meet it at distances t."""
    points = origin + t[:, None] * directions
    normals = np.zeros_like(points)
    normals[:, [0, 2]] = (stage.axis - points[:, [0, 2]]) / np.float32(stage.wall_radius)  # inwards
    footprint = t * metres_per_pixel / np.maximum(np.abs((normals * directions).sum(1)), 0.1)
    return _shade(look.wall(points, footprint), normals)


def _render_view(subject: _Subject, look: SceneLook, stage: Stage, camera: Camera, width: int, height: int):
    """(image (H, W, 3) uint8, mask (H, W) bool, labels (H, W) uint8) of one view."""
    center = camera.center.astype(np.float32)
    directions = pixel_rays(camera, width, height).reshape(-1, 3)
    n = len(directions)
    metres_per_pixel = np.float32(1.0 / camera.K[0, 0])

    # The person: only the rays in the box around its projection are cast.
    uv, _ = camera.project(subject.vertices)
    c0, r0 = np.maximum(np.floor(uv.min(0)).astype(int) - 2, 0)
    c1, r1 = np.minimum(np.ceil(uv.max(0)).astype(int) + 2, [width, height])
    rows, cols = np.meshgrid(np.arange(r0, r1), np.arange(c0, c1), indexing="ij")
    boxed = (rows * width + cols).ravel()
    t_box, face_box, weights_box = subject.cast(center, directions[boxed])
    hit = np.isfinite(t_box)
    person = boxed[hit]
    face, weights = face_box[hit], weights_box[hit]

    colour = np.empty((n, 3), np.float32)
    label_image = np.full(n, IGNORE_LABEL, np.uint8)
    if len(person):
        d = directions[person]
        points = center + t_box[hit, None] * d
        corners = subject.faces[face]
        normals = (subject.normals[corners] * weights[:, :, None]).sum(1)
        normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-8)
        facing = (normals * d).sum(1)
        normals[facing > 0] *= -1
        labels = subject.labels[corners[np.arange(len(face)), weights.argmax(1)]]
        footprint = t_box[hit] * metres_per_pixel / np.maximum(np.abs(facing), 0.25)
        colour[person] = _shade(look.subject(points, labels, footprint), normals)
        label_image[person] = labels

    # The floor and the wall where the person is not.
    rest = np.ones(n, bool)
    rest[person] = False
    rest = np.flatnonzero(rest)
    d = directions[rest]
    t_floor, t_wall = _stage_hits(stage, center, d)
    on_floor = t_floor < t_wall
    colour[rest[on_floor]] = _floor_colour(look, center, d[on_floor], t_floor[on_floor], metres_per_pixel)
    colour[rest[~on_floor]] = _wall_colour(look, stage, center, d[~on_floor], t_wall[~on_floor], metres_per_pixel)

    image = np.clip(colour * 255 + 0.5, 0, 255).astype(np.uint8).reshape(height, width, 3)
    mask = np.zeros(n, bool)
    mask[person] = True
    return image, mask.reshape(height, width), label_image.reshape(height, width)


def render_views(scan, options: PhotoOptions = PhotoOptions(), rng: np.random.Generator | None = None) -> PhotoSet:
    """Photos of a scan (a SyntheticScan, or anything with vertices (N, 3) metres in the canonical frame,
    faces (F, 3) and labels (N,)) standing on a floor at its lowest point, from `ring_cameras`.

    The same scan, options and generator state give byte-identical images."""
    rng = np.random.default_rng(0) if rng is None else rng
    width, height = options.image_size
    subject = _Subject(scan)
    lo, hi = subject.vertices.min(0), subject.vertices.max(0)
    stage = Stage(float(lo[1]), np.array([(lo[0] + hi[0]) / 2, (lo[2] + hi[2]) / 2], np.float32),
                  float(options.wall_radius))
    cameras = ring_cameras(subject.vertices.astype(np.float64), options, rng)
    look = SceneLook(rng, stage)
    images, masks, label_images = [], [], []
    for camera in cameras:
        image, mask, labels = _render_view(subject, look, stage, camera, width, height)
        images.append(image)
        masks.append(mask)
        label_images.append(labels)
    return PhotoSet(width, height, images, masks, label_images, cameras, stage.floor_y, float(hi[1] - lo[1]),
                    options.focal_35mm)


def make_photo_set(body, rng: np.random.Generator, options: PhotoOptions = PhotoOptions()) -> tuple:
    """(SyntheticScan, PhotoSet): a new dressed person (`scans.make_scan` with options.scan) and its photos,
    both drawn from `rng` (the photos after the person)."""
    scan = scans.make_scan(body, rng, options.scan)
    return scan, render_views(scan, options, rng)


def _exif(width: int, height: int, focal_35mm: int) -> Image.Exif:
    exif = Image.Exif()
    exif[_TAG_MAKE] = EXIF_MAKE
    exif[_TAG_MODEL] = EXIF_MODEL
    focal_mm = Fraction(float(focal_35mm) * SENSOR_DIAGONAL_MM / FULL_FRAME_DIAGONAL_MM).limit_denominator(1000)
    sub = exif.get_ifd(_TAG_EXIF_IFD)
    sub[_TAG_FOCAL_LENGTH] = TiffImagePlugin.IFDRational(focal_mm.numerator, focal_mm.denominator)
    sub[_TAG_FOCAL_35MM] = int(focal_35mm)
    return exif


def exif_focal_pixels(path) -> float | None:
    """The focal length in pixels that a JPEG's EXIF FocalLengthIn35mmFilm gives (f35 / 43.27 * diagonal),
    None where it has none."""
    with Image.open(path) as image:
        focal_35mm = image.getexif().get_ifd(_TAG_EXIF_IFD).get(_TAG_FOCAL_35MM)
        if not focal_35mm:
            return None
        return focal_pixels(image.width, image.height, float(focal_35mm))


def view_name(k: int) -> str:
    return f"view_{k:03d}"


def write_photo_set(path, scan, photo_set: PhotoSet, body_name: str, seed=None, quality: int = 92) -> None:
    """Write a set's folder (layout in the module docstring): photos (JPEG `quality`), cameras, masks, labels,
    the scan (`write_scan_folder`, with `seed` recorded in its outfit.json)."""
    images_dir = os.path.join(path, "images")
    truth_dir = os.path.join(path, "truth")
    for folder in (images_dir, os.path.join(truth_dir, "masks"), os.path.join(truth_dir, "labels")):
        os.makedirs(folder, exist_ok=True)
    exif = _exif(photo_set.width, photo_set.height, photo_set.focal_35mm)
    views = []
    for k, (image, mask, labels, camera) in enumerate(
        zip(photo_set.images, photo_set.masks, photo_set.labels, photo_set.cameras)
    ):
        name = view_name(k)
        Image.fromarray(image).save(os.path.join(images_dir, name + ".jpg"), quality=quality, subsampling="4:2:0",
                                    exif=exif)
        Image.fromarray(mask.astype(np.uint8) * 255).save(os.path.join(truth_dir, "masks", name + ".png"))
        Image.fromarray(labels).save(os.path.join(truth_dir, "labels", name + ".png"))
        views.append({"image": name + ".jpg", "K": camera.K.tolist(), "R": camera.R.tolist(),
                      "t": camera.t.tolist(), "center": camera.center.tolist()})
    record = {"width": photo_set.width, "height": photo_set.height, "frame": FRAME_NOTE,
              "floor_y": photo_set.floor_y, "subject_height": photo_set.subject_height,
              "focal_35mm": photo_set.focal_35mm, "views": views}
    with open(os.path.join(truth_dir, "cameras.json"), "w") as handle:
        json.dump(record, handle, indent=1)
    write_scan_folder(os.path.join(truth_dir, "scan"), scan, body_name, seed=seed)


def read_cameras(path) -> tuple:
    """(cameras, record) of a set folder's truth/cameras.json: a Camera per view and the whole record."""
    with open(os.path.join(path, "truth", "cameras.json")) as handle:
        record = json.load(handle)
    cameras = [Camera(np.array(v["K"]), np.array(v["R"]), np.array(v["t"])) for v in record["views"]]
    return cameras, record
