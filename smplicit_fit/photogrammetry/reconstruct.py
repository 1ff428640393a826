"""Photos to a coloured person surface in metres: cameras (structure from motion), the world frame (floor,
up, scale), person masks made consistent across views, 3D joints from the 2D ones, the visual hull and its
colours. What `fit_photos` fits, and what the outfit folder keeps of it (scan.ply, sfm/, masks/)."""
import os
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from .colour import vertex_colours
from .frame import WorldFrame, facing_yaw, level_frame, yaw_rotation
from .hull import DETECTED_MISSES_SHARE, consistent_masks, simplified, visual_hull
from .masks import check_person_seen, detected_people, user_masks
from .photos import read_photos
from .sfm import SfmOptions, run_sfm

ASSUMED_HEIGHT = 1.70  # metres: the subject's height when --height is not given
HULL_CELLS = 300  # fine voxels along the person's height (about 6 mm for a 1.7 m person)
SCAN_FACES = 100_000  # the hull surface is decimated to about this many triangles


@dataclass
class ReconstructionOptions:
    """How a photo set is turned into a person surface. masks: a folder of the user's masks (else found);
    height: the subject's height in metres (else ASSUMED_HEIGHT, noted); max_size: the working images'
    longer side in pixels; jobs: CPU threads for structure from motion."""

    masks: str | None = None
    height: float | None = None
    max_size: int = 1024
    jobs: int = 2
    seed: int = 0
    max_features: int = 2048


@dataclass
class PhotoScan:
    """A reconstructed photo set, in the world frame (metres, z up, floor z = 0, person at the origin).

    vertices (V, 3), faces (F, 3), colours (V, 3) uint8: the person's surface; views: registered
    `sfm.View`s in the world frame; photos: the registered photos; masks: their consistent person masks;
    joints: name -> (3,) triangulated joints; sfm: the SfmResult (COLMAP frame); frame: COLMAP -> world;
    seconds: per step; notes: one-line messages; summary: numbers for outfit.json."""

    vertices: np.ndarray
    faces: np.ndarray
    colours: np.ndarray
    views: list
    photos: list
    masks: list
    joints: dict
    sfm: object
    frame: WorldFrame
    seconds: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    summary: dict = field(default_factory=dict)


def reconstruct_person(folder, work_dir: str, options: ReconstructionOptions = ReconstructionOptions(),
                       on_step=None) -> PhotoScan:
    """The person of the photos in `folder` as a coloured surface with cameras. on_step(name, seconds)."""
    if options.height is not None and not 0.5 <= options.height <= 2.6:
        raise InputError(f"--height {options.height}: give the subject's height in metres (0.5-2.6)")
    seconds, notes = {}, []

    def step(name, started):
        seconds[name] = time.perf_counter() - started
        if on_step:
            on_step(name, seconds[name])

    started = time.perf_counter()
    photos = read_photos(folder, options.max_size)
    step("read", started)
    sfm = run_sfm(photos, work_dir, SfmOptions(max_features=options.max_features, threads=options.jobs,
                                               seed=options.seed), on_step)
    seconds.update(sfm.seconds)
    registered = {view.name for view in sfm.views}
    if len(registered) < 0.9 * len(photos):
        notes.append(f"{len(registered)} of {len(photos)} photos registered; the others are left out")
    photos = [p for p in photos if p.name in registered]

    started = time.perf_counter()
    if options.masks:
        masks, landmarks, visibility = user_masks(options.masks, photos), None, None
        check_person_seen(masks, [p.name for p in photos], "the --masks given")
    else:
        masks, landmarks, visibility = detected_people(photos)
        check_person_seen(masks, [p.name for p in photos], "person detector")
    step("masks", started)

    started = time.perf_counter()
    frame = level_frame(sfm.views, sfm.points, options.seed)
    if not frame.floor_found:
        notes.append("no floor plane in the sparse points: up is the cameras' mean up and the floor the feet")
    views = [v.transformed(frame.scale, frame.rotation, frame.translation) for v in sfm.views]
    distance = float(np.median([np.linalg.norm(v.center[:2]) for v in views]))
    top = 1.4 * max(max(v.center[2] for v in views), distance)
    hull = visual_hull(views, masks, np.zeros(2), 0.45 * distance, top, HULL_CELLS,
                       0.0 if options.masks else DETECTED_MISSES_SHARE)
    if hull is None:
        raise InputError("the person masks do not agree between photos (no point lies inside all of them): "
                         "is it one person standing still, and are the masks right?")
    lift = 0.0 if frame.floor_found else -float(hull.vertices[:, 2].min())
    hull_height = float(hull.vertices[:, 2].max()) + lift
    height = options.height or ASSUMED_HEIGHT
    if options.height is None:
        notes.append(f"no --height: the scale assumes the person is {ASSUMED_HEIGHT:.2f} m tall; "
                     "pass --height METRES for true size")
    factor = height / hull_height
    frame = frame.with_scale(factor, lift * factor)
    views = [v.transformed(frame.scale, frame.rotation, frame.translation) for v in sfm.views]
    vertices = (hull.vertices + np.array([0, 0, lift])) * factor
    voxels = (hull.voxels + np.array([0, 0, lift])) * factor
    hull = hull._replace(vertices=vertices, voxels=voxels, voxel=hull.voxel * factor)
    masks = consistent_masks(views, masks, hull)
    vertices, faces = simplified(hull.vertices, hull.faces, SCAN_FACES)
    joints = {} if landmarks is None else triangulated_joints(views, landmarks, visibility, options.seed)
    yaw = facing_yaw(joints)
    if yaw is not None:  # the person faces -y, as the body model does: previews show the front as the front
        frame = frame.turned(yaw)
        turn = yaw_rotation(yaw)
        vertices = vertices @ turn.T
        joints = {name: turn @ xyz for name, xyz in joints.items()}
        views = [v.transformed(frame.scale, frame.rotation, frame.translation) for v in sfm.views]
    step("dense", started)

    started = time.perf_counter()
    colours, _ = vertex_colours(vertices, faces, views, [p.image for p in photos])
    step("colour", started)

    summary = {
        "photos": int(sfm.photos_in),
        "registered": len(views),
        "mean_reprojection_px": round(sfm.mean_reprojection_px, 3),
        "focal_px": [round(float(v.K[0, 0]), 2) for v in views[:1]][0],
        "working_size": list(photos[0].size),
        "scale_from": "height" if options.height else "assumed",
        "height_m": height,
        "floor_found": frame.floor_found,
        "joints_triangulated": sorted(joints),
        "masks": "given" if options.masks else "detected",
    }
    return PhotoScan(vertices, faces, colours, views, photos, masks, joints, sfm, frame, seconds, notes, summary)


def triangulated_joints(views, landmarks, visibility, seed: int) -> dict:
    """Body joint name -> (3,) world position, from the detector's 2D landmarks seen in two or more views."""
    from .person import JOINT_LANDMARKS
    from .triangulate import named_points, projection_matrices, triangulate_joints

    K = np.array([v.K for v in views])
    R = np.array([v.R for v in views])
    t = np.array([v.t for v in views])
    names = list(JOINT_LANDMARKS)
    index = [JOINT_LANDMARKS[n] for n in names]
    triangulated = triangulate_joints(projection_matrices(K, R, t), landmarks[:, index], visibility[:, index],
                                      rng=np.random.default_rng([seed, 41]))
    return {name: np.asarray(xyz) for name, xyz in named_points(names, triangulated).items()}


def write_sfm_model(photo_scan: PhotoScan, folder: str) -> None:
    """The kept COLMAP model as a text model (cameras.txt, images.txt, points3D.txt) in the world frame, its
    cameras and keypoints at the photos' own sizes: COLMAP's GUI opens it over the user's photos."""
    import pycolmap

    os.makedirs(folder, exist_ok=True)
    frame = photo_scan.frame
    model = pycolmap.Reconstruction(photo_scan.sfm.reconstruction)  # a copy: the kept one stays as it was
    model.transform(pycolmap.Sim3d(frame.scale, pycolmap.Rotation3d(frame.rotation), frame.translation))
    photos = {photo.name: photo for photo in photo_scan.photos}
    rescaled = set()
    for image in model.images.values():
        photo = photos[image.name]
        if photo.scale == 1.0:
            continue
        for point in image.points2D:
            point.xy = point.xy / photo.scale
        if image.camera_id not in rescaled:
            model.cameras[image.camera_id].rescale(*photo.file_size)
            rescaled.add(image.camera_id)
    model.write_text(folder)
