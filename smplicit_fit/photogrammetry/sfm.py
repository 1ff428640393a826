"""Structure from motion on the CPU with pycolmap: SIFT on the working images, exhaustive matching for small
sets and sequential matching (by file name, as a phone numbers its shots) for large ones, incremental mapping.
The largest model is kept; its cameras are returned in working pixels and COLMAP's arbitrary world frame."""
import os
import time
from dataclasses import dataclass

import numpy as np
import pycolmap
from PIL import Image

from ..errors import InputError
from .photos import Photo

EXHAUSTIVE_UP_TO = 60  # photos; beyond this each is matched to its neighbours by name only


@dataclass
class SfmOptions:
    max_features: int = 2048  # SIFT features per image: matching time grows with its square
    threads: int = 2  # for matching (feature extraction and mapping run on one: see why there)
    seed: int = 0
    sequential_overlap: int = 12  # neighbours by name each photo is matched to, in a large set


@dataclass
class View:
    """One registered photo: pixel = distort(K (R X + t)), COLMAP's SIMPLE_RADIAL model (one k1).

    name: the photo's file name; K (3, 3) in working pixels; k1: radial distortion; R (3, 3), t (3,): world
    to camera (x right, y down, z forward) in the frame of the points they came with.
    """

    name: str
    K: np.ndarray
    k1: float
    R: np.ndarray
    t: np.ndarray
    width: int
    height: int

    @property
    def center(self) -> np.ndarray:
        return -self.R.T @ self.t

    def project(self, points: np.ndarray) -> tuple:
        """Pixels (N, 2) (x right, y down, centre of the top-left pixel at 0.5) and depths (N,) of world
        points (N, 3)."""
        cam = points @ self.R.T + self.t
        depth = cam[:, 2]
        xy = cam[:, :2] / np.where(np.abs(depth) > 1e-9, depth, 1e-9)[:, None]
        radial = 1 + self.k1 * (xy**2).sum(1, keepdims=True)
        xy = xy * radial
        return xy * np.diag(self.K)[:2] + self.K[:2, 2], depth

    def pixel_indices(self, points: np.ndarray, shape: tuple) -> tuple:
        """(rows (N,), columns (N,), inside (N,) bool, depths (N,)) of the pixels of an image of `shape`
        (H, W, ...) that world points (N, 3) fall in; inside: in front of the camera and within the image."""
        pixels, depth = self.project(points)
        columns = np.floor(pixels[:, 0]).astype(int)
        rows = np.floor(pixels[:, 1]).astype(int)
        inside = (depth > 0) & (columns >= 0) & (rows >= 0) & (columns < shape[1]) & (rows < shape[0])
        return rows, columns, inside, depth

    def transformed(self, scale: float, rotation: np.ndarray, translation: np.ndarray) -> "View":
        """The same camera in the frame X' = scale * rotation X + translation."""
        R = self.R @ rotation.T
        t = scale * self.t - R @ translation
        return View(self.name, self.K, self.k1, R, t, self.width, self.height)


@dataclass
class SfmResult:
    """The kept model: its views (registered photos, in input order), sparse points (M, 3), the mean
    reprojection error, per-step seconds, and the pycolmap Reconstruction itself (to write the text model)."""

    views: list
    points: np.ndarray
    mean_reprojection_px: float
    seconds: dict
    reconstruction: object
    photos_in: int


def run_sfm(photos: list[Photo], work_dir: str, options: SfmOptions = SfmOptions(), on_step=None) -> SfmResult:
    """Cameras and sparse points of `photos`. on_step(name, seconds) after features, matching and mapping.

    A set where fewer than 3 photos, or fewer than half of them, register is refused with a one-line
    InputError: no fit can come from it."""
    image_dir = os.path.join(work_dir, "images")
    os.makedirs(image_dir, exist_ok=True)
    for photo in photos:  # under the photo's own name, so that the model names the user's files
        is_png = photo.name.lower().endswith(".png")
        Image.fromarray(photo.image).save(os.path.join(image_dir, photo.name), format="PNG" if is_png else "JPEG",
                                          **({"compress_level": 1} if is_png else {"quality": 95}))
    database = os.path.join(work_dir, "database.db")
    seconds = {}
    started = time.perf_counter()
    mode = _camera_mode(photos)
    pycolmap.extract_features(database, image_dir, image_names=[p.name for p in photos],
                              camera_mode=mode, reader_options=_reader_options(photos, mode),
                              extraction_options=_extraction_options(options), device=pycolmap.Device.cpu)
    seconds["features"] = _step(on_step, "features", started)
    started = time.perf_counter()
    matching = pycolmap.FeatureMatchingOptions(num_threads=options.threads, use_gpu=False)
    verification = pycolmap.TwoViewGeometryOptions()
    verification.ransac.random_seed = options.seed  # unseeded, two threads verify pairs differently each run
    if len(photos) <= EXHAUSTIVE_UP_TO:
        pycolmap.match_exhaustive(database, matching_options=matching, verification_options=verification,
                                  device=pycolmap.Device.cpu)
    else:
        pairing = pycolmap.SequentialPairingOptions(overlap=options.sequential_overlap, quadratic_overlap=True)
        pycolmap.match_sequential(database, matching_options=matching, pairing_options=pairing,
                                  verification_options=verification, device=pycolmap.Device.cpu)
    seconds["matching"] = _step(on_step, "matching", started)
    started = time.perf_counter()
    # One thread: with two, the bundle adjustments' order differs from run to run and so do the cameras.
    mapping = pycolmap.IncrementalPipelineOptions(num_threads=1, random_seed=options.seed, extract_colors=True)
    models = pycolmap.incremental_mapping(database, image_dir, os.path.join(work_dir, "sparse"), mapping)
    seconds["mapping"] = _step(on_step, "mapping", started)
    if not models:
        raise InputError(f"structure from motion registered no photos of {len(photos)}: they do not overlap "
                         "enough (take 20-40 photos walking round the person, each sharing most of the view "
                         "with the next)")
    ranked = sorted(models.values(), key=lambda r: r.num_reg_images(), reverse=True)
    reconstruction, registered = ranked[0], ranked[0].num_reg_images()
    if len(ranked) > 1 and ranked[1].num_reg_images() >= max(3, 0.2 * len(photos)):
        raise InputError(f"the photos make {len(ranked)} separate scenes ({registered} and "
                         f"{ranked[1].num_reg_images()} photos): give one person's photos alone")
    if registered < 3 or registered < len(photos) / 2:
        raise InputError(f"structure from motion registered only {registered} of {len(photos)} photos in one "
                         "model: are they all of one scene, each sharing most of the view with the next?")
    return _result(reconstruction, photos, seconds)


def _step(on_step, name, started):
    elapsed = time.perf_counter() - started
    if on_step:
        on_step(name, elapsed)
    return elapsed


def _camera_mode(photos):
    """One camera for the whole set where every photo says it came from the same phone at the same zoom."""
    keys = {p.camera_key for p in photos}
    return pycolmap.CameraMode.SINGLE if len(keys) == 1 and photos[0].focal_px else pycolmap.CameraMode.PER_IMAGE


def _reader_options(photos, mode):
    options = pycolmap.ImageReaderOptions(camera_model="SIMPLE_RADIAL")
    first = photos[0]
    if mode == pycolmap.CameraMode.SINGLE:
        width, height = first.size
        options.camera_params = f"{first.focal_px},{width / 2},{height / 2},0"
    return options


def _extraction_options(options: SfmOptions):
    # One thread: with two, images reach the database in a different order from run to run.
    extraction = pycolmap.FeatureExtractionOptions(num_threads=1, use_gpu=False)
    extraction.sift.max_num_features = options.max_features
    extraction.sift.first_octave = 0
    return extraction


def _result(reconstruction, photos, seconds) -> SfmResult:
    by_name = {}
    for image in reconstruction.images.values():
        if not image.has_pose:
            continue
        camera = image.camera
        f, cx, cy, k1 = camera.params
        pose = image.cam_from_world()
        by_name[image.name] = View(
            image.name, np.array([[f, 0, cx], [0, f, cy], [0, 0, 1.0]]), float(k1),
            np.asarray(pose.rotation.matrix()), np.asarray(pose.translation), camera.width, camera.height)
    views = [by_name[p.name] for p in photos if p.name in by_name]
    points = np.array([p.xyz for p in reconstruction.points3D.values()]).reshape(-1, 3)
    return SfmResult(views, points, float(reconstruction.compute_mean_reprojection_error()),
                     seconds, reconstruction, len(photos))
