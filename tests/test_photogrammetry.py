"""Unit tests of smplicit_fit.photogrammetry: reading photos (EXIF), cameras (sfm.View), the world frame, the
visual hull, vertex colours, the silhouette terms and the person masks. Synthetic cameras and solids only:
no structure from motion, no person detector."""
import numpy as np
import pytest
import torch
import trimesh
from PIL import Image
from scipy.spatial.transform import Rotation

from smplicit_fit.errors import InputError
from smplicit_fit.geometry.transforms import similarity_transform
from smplicit_fit.photogrammetry import colour, frame, hull, masks, photos, silhouette
from smplicit_fit.photogrammetry.sfm import View

WIDTH, HEIGHT, FOCAL = 160, 120, 150.0  # the synthetic views' image size and focal length, pixels


def look_at(centre, target) -> tuple:
    """(R, t) world -> camera (x right, y down, z forward) of a camera at `centre` looking at `target`, world z
    up (image up is world up)."""
    centre, target = np.asarray(centre, float), np.asarray(target, float)
    forward = (target - centre) / np.linalg.norm(target - centre)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    R = np.stack([right, down, forward])
    return R, -R @ centre


def view_at(centre, target, name="v", width=WIDTH, height=HEIGHT, focal=FOCAL, k1=0.0) -> View:
    R, t = look_at(centre, target)
    K = np.array([[focal, 0, width / 2], [0, focal, height / 2], [0, 0, 1.0]])
    return View(name, K, k1, R, t, width, height)


def ring_views(count, distance, heights, target, **kwargs) -> list:
    """`count` views evenly round the vertical axis through `target`, at `distance` from it, their heights
    taken in turn from `heights`, all looking at `target`."""
    views = []
    for k in range(count):
        angle = 2 * np.pi * k / count
        centre = [target[0] + distance * np.cos(angle), target[1] + distance * np.sin(angle), heights[k % len(heights)]]
        views.append(view_at(centre, target, name=f"view_{k:03d}", **kwargs))
    return views


def pixel_rays(view) -> np.ndarray:
    """Unit world directions (H, W, 3) through the pixel centres of a view without distortion."""
    u, v = np.meshgrid(np.arange(view.width) + 0.5, np.arange(view.height) + 0.5)
    camera = np.stack([(u - view.K[0, 2]) / view.K[0, 0], (v - view.K[1, 2]) / view.K[1, 1], np.ones_like(u)], -1)
    directions = camera @ view.R  # R^T d for row vectors
    return directions / np.linalg.norm(directions, axis=-1, keepdims=True)


def sphere_mask(view, centre, radius) -> np.ndarray:
    """(H, W) bool: the pixels whose centre's ray hits the sphere (an exact silhouette)."""
    directions = pixel_rays(view)
    to_centre = np.asarray(centre, float) - view.center
    along = directions @ to_centre
    return (along > 0) & (to_centre @ to_centre - along**2 < radius**2)


def random_rotation(rng) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


# --- photos.read_photos --------------------------------------------------------------------------------------------


def _exif(orientation=None, focal_35mm=None, focal_mm=None) -> Image.Exif:
    exif = Image.Exif()
    exif[photos.EXIF_MAKE] = "acme"
    exif[photos.EXIF_MODEL] = "phone"
    if orientation is not None:
        exif[0x0112] = orientation
    sub = exif.get_ifd(photos.EXIF_IFD)
    if focal_35mm is not None:
        sub[photos.EXIF_FOCAL_35MM] = focal_35mm
    if focal_mm is not None:
        sub[photos.EXIF_FOCAL_LENGTH] = focal_mm
    return exif


def _marked_image(width, height) -> np.ndarray:
    """Grey with a red block in the stored image's top-left corner: where it ends up tells the rotation."""
    image = np.full((height, width, 3), 128, np.uint8)
    image[: height // 4, : width // 4] = (255, 0, 0)
    return image


def test_read_photos_honours_exif_orientation(tmp_path):
    Image.fromarray(_marked_image(400, 300)).save(tmp_path / "a.jpg", quality=95, exif=_exif(orientation=6))
    for name in ("b.jpg", "c.jpg"):
        Image.fromarray(_marked_image(400, 300)).save(tmp_path / name, quality=95, exif=_exif(orientation=1))
    read = photos.read_photos(tmp_path, max_size=1024)
    assert [p.name for p in read] == ["a.jpg", "b.jpg", "c.jpg"]
    rotated, plain = read[0], read[1]
    assert rotated.size == (300, 400) and rotated.image.shape == (400, 300, 3)  # upright: turned a quarter
    assert plain.size == (400, 300)
    # Orientation 6 is shown turned 90 degrees clockwise: the stored top-left corner is at the top right.
    red = (rotated.image[..., 0] > 200) & (rotated.image[..., 1] < 60)
    rows, columns = np.nonzero(red)
    assert rows.max() < 100 and columns.min() > 200
    assert rotated.scale == 1.0 and rotated.focal_px is None


def test_read_photos_focal_from_35mm_equivalent(tmp_path):
    for name in ("a.jpg", "b.jpg", "c.jpg"):
        Image.fromarray(_marked_image(800, 600)).save(tmp_path / name, quality=90,
                                                      exif=_exif(orientation=6, focal_35mm=26))
    full = photos.read_photos(tmp_path, max_size=1024)
    for photo in full:
        assert photo.size == (600, 800)
        assert photo.focal_px == pytest.approx(26 / 43.27 * np.hypot(800, 600), rel=1e-9)  # 360.5 px
        assert photo.camera_key == full[0].camera_key
    half = photos.read_photos(tmp_path, max_size=400)  # the longer side 800 -> 400: half size, half the focal
    for photo in half:
        assert photo.size == (300, 400) and photo.scale == pytest.approx(0.5)
        assert photo.file_size == (600, 800)  # upright, as the file holds it
        assert photo.focal_px == pytest.approx(0.5 * full[0].focal_px, rel=1e-9)
    never_enlarged = photos.read_photos(tmp_path, max_size=4000)
    assert never_enlarged[0].size == (600, 800) and never_enlarged[0].scale == 1.0


def test_read_photos_png_without_exif_has_no_focal(tmp_path):
    for name in ("a.png", "b.png", "c.PNG"):
        Image.fromarray(_marked_image(320, 240)).save(tmp_path / name)
    (tmp_path / "notes.txt").write_text("not a photo")
    read = photos.read_photos(tmp_path)
    assert [p.name for p in read] == ["a.png", "b.png", "c.PNG"]
    assert all(p.focal_px is None and p.size == (320, 240) and p.image.dtype == np.uint8 for p in read)


def test_read_photos_errors(tmp_path):
    with pytest.raises(InputError, match="no such folder"):
        photos.read_photos(tmp_path / "missing")
    with pytest.raises(InputError, match="no photos"):
        photos.read_photos(tmp_path)
    for name in ("a.png", "b.png"):
        Image.fromarray(_marked_image(320, 240)).save(tmp_path / name)
    with pytest.raises(InputError, match="2 photo"):
        photos.read_photos(tmp_path)
    (tmp_path / "c.jpg").write_text("this is text, not a JPEG")
    with pytest.raises(InputError, match="c.jpg: not a readable image"):
        photos.read_photos(tmp_path)
    with pytest.raises(InputError, match="--max-size"):
        photos.read_photos(tmp_path, max_size=100)


# --- sfm.View ------------------------------------------------------------------------------------------------------


def test_view_project_pinhole_with_radial_distortion():
    view = View("v", np.array([[200.0, 0, 80], [0, 200.0, 60], [0, 0, 1]]), 0.05, np.eye(3), np.array([0, 0, 2.0]),
                160, 120)
    pixels, depth = view.project(np.array([[0.0, 0.0, 0.0], [0.2, -0.1, 0.0]]))
    np.testing.assert_allclose(depth, [2.0, 2.0])
    np.testing.assert_allclose(pixels[0], [80, 60])
    x, y = 0.1, -0.05  # normalised coordinates of the second point
    radial = 1 + 0.05 * (x * x + y * y)
    np.testing.assert_allclose(pixels[1], [80 + 200 * x * radial, 60 + 200 * y * radial])
    np.testing.assert_allclose(view.center, [0, 0, -2.0])


def test_view_transformed_sees_the_transformed_point():
    rng = np.random.default_rng(4)
    view = view_at([2.0, 0.5, 1.2], [0, 0, 0.9], k1=-0.03)
    points = rng.uniform(-0.3, 0.3, (50, 3)) + [0, 0, 0.9]
    scale, rotation, translation = 0.37, random_rotation(rng), rng.normal(size=3)
    moved = view.transformed(scale, rotation, translation)
    pixels, depth = view.project(points)
    moved_pixels, moved_depth = moved.project(scale * points @ rotation.T + translation)
    np.testing.assert_allclose(moved_pixels, pixels, atol=1e-9)
    np.testing.assert_allclose(moved_depth, scale * depth, rtol=1e-9)
    np.testing.assert_allclose(moved.center, scale * rotation @ view.center + translation, atol=1e-12)
    np.testing.assert_allclose(moved.R @ moved.R.T, np.eye(3), atol=1e-12)
    assert moved.k1 == view.k1 and moved.K is view.K


# --- frame ---------------------------------------------------------------------------------------------------------

TARGET = np.array([0.0, 0.0, 0.9])  # where the cameras look: a person's middle, in the true world frame


def _scene(rng, tilt_deg=10.0, floor=True, ceiling=False):
    """(views, points) in a true world frame (z up, floor z = 0, the person on the origin): 16 cameras round
    the person whose rig is tilted by `tilt_deg` about x through TARGET (so that the cameras' up is off the
    floor's normal), floor points on a disc, a person-like cluster, optionally more points on a ceiling."""
    tilt = np.radians(tilt_deg)
    rig = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    views = []
    for view in ring_views(16, 2.5, [1.4, 1.3], TARGET):
        # The whole rig turned about TARGET: X_cam = R (rig^T (X - T) + T) + t.
        views.append(View(view.name, view.K, 0.0, view.R @ rig.T, view.t + view.R @ (TARGET - rig.T @ TARGET),
                          view.width, view.height))
    parts = []
    if floor:
        radius, angle = 2.0 * np.sqrt(rng.uniform(0, 1, 600)), rng.uniform(0, 2 * np.pi, 600)
        parts.append(np.stack([radius * np.cos(angle), radius * np.sin(angle), rng.normal(0, 0.003, 600)], 1))
    angle = rng.uniform(0, 2 * np.pi, 400)
    parts.append(np.stack([0.2 * np.cos(angle), 0.15 * np.sin(angle), rng.uniform(0.0, 1.7, 400)], 1))
    if ceiling:
        parts.append(np.column_stack([rng.uniform(-2, 2, (900, 2)), np.full(900, 2.6)]))
    return views, np.concatenate(parts)


def _to_sfm(views, points, scale, rotation, translation):
    return ([v.transformed(scale, rotation, translation) for v in views], scale * points @ rotation.T + translation)


@pytest.mark.parametrize("ceiling", [False, True])
def test_level_frame_puts_the_floor_at_z0_and_the_person_on_the_origin(ceiling):
    rng = np.random.default_rng(1)
    views, points = _scene(rng, ceiling=ceiling)
    scale, rotation, translation = 0.4, random_rotation(rng), np.array([1.0, -2.0, 0.5])
    sfm_views, sfm_points = _to_sfm(views, points, scale, rotation, translation)
    world = frame.level_frame(sfm_views, sfm_points, seed=0)
    assert world.floor_found and world.scale == 1.0
    np.testing.assert_allclose(world.rotation @ world.rotation.T, np.eye(3), atol=1e-9)
    # z is the floor's normal (not the cameras' up, 10 degrees off it), pointing up.
    up = world.rotation @ rotation @ [0.0, 0.0, 1.0]
    assert np.degrees(np.arccos(np.clip(up[2], -1, 1))) < 0.5
    levelled = world.apply(sfm_points)
    floor_z = levelled[: 600, 2]
    assert np.abs(np.median(floor_z)) < 0.002 * scale and np.abs(floor_z).max() < 0.02 * scale
    # The person stands on the origin: the look point straight above it, at its height in SfM units.
    look = world.apply((scale * rotation @ TARGET + translation)[None])[0]
    np.testing.assert_allclose(look, [0, 0, scale * TARGET[2]], atol=0.005 * scale)
    person = levelled[600:1000]
    assert person[:, 2].min() > -0.01 * scale and abs(person[:, 2].max() - scale * 1.7) < 0.01 * scale


def test_level_frame_without_a_floor_takes_the_cameras_up():
    rng = np.random.default_rng(2)
    views, points = _scene(rng, tilt_deg=0.0, floor=False)
    rotation = random_rotation(rng)
    sfm_views, sfm_points = _to_sfm(views, points[:40], 2.0, rotation, np.zeros(3))  # too few points for a plane
    world = frame.level_frame(sfm_views, sfm_points)
    assert not world.floor_found
    up = world.rotation @ rotation @ [0.0, 0.0, 1.0]
    assert up[2] > np.cos(np.radians(0.5))
    look = world.apply((2.0 * rotation @ TARGET)[None])[0]
    np.testing.assert_allclose(look[:2], 0, atol=1e-6)


def _joints_facing(facing_angle: float, lift=0.0) -> dict:
    """World joints (z up) of a person facing the horizontal direction at `facing_angle` (radians from +x);
    their left is facing x up... i.e. up x facing."""
    facing = np.array([np.cos(facing_angle), np.sin(facing_angle), 0.0])
    left = np.cross([0.0, 0.0, 1.0], facing)
    centre = np.array([0.3, -0.2, 1.0 + lift])
    return {"left_shoulder": centre + 0.2 * left + [0, 0, 0.45], "right_shoulder": centre - 0.2 * left + [0, 0, 0.45],
            "left_hip": centre + 0.1 * left, "right_hip": centre - 0.1 * left, "nose": centre + [0, 0, 0.6]}


def test_facing_yaw_turns_the_person_to_face_minus_y():
    rest = _joints_facing(-np.pi / 2)  # facing -y: their left is +x, as the body model's rest pose
    assert np.allclose(rest["left_hip"] - rest["right_hip"], [0.2, 0, 0])
    assert abs(np.angle(np.exp(1j * frame.facing_yaw(rest)))) < 1e-9
    assert frame.facing_yaw(_joints_facing(0.0)) == pytest.approx(-np.pi / 2)  # facing +x: a quarter turn clockwise
    for facing_angle in np.linspace(-3, 3, 7):
        joints = _joints_facing(facing_angle)
        yaw = frame.facing_yaw(joints)
        turn = frame.yaw_rotation(yaw)
        turned = {name: turn @ xyz for name, xyz in joints.items()}
        left = turned["left_shoulder"] - turned["right_shoulder"]
        np.testing.assert_allclose(left / np.linalg.norm(left), [1, 0, 0], atol=1e-9)
        facing = np.cross(left, [0, 0, 1])
        np.testing.assert_allclose(facing / np.linalg.norm(facing), [0, -1, 0], atol=1e-9)


def test_facing_yaw_needs_a_left_right_pair():
    joints = _joints_facing(0.3)
    assert frame.facing_yaw({"nose": joints["nose"]}) is None
    assert frame.facing_yaw({"left_shoulder": joints["left_shoulder"]}) is None  # one side alone
    hips_only = {k: joints[k] for k in ("left_hip", "right_hip")}
    assert frame.facing_yaw(hips_only) == pytest.approx(frame.facing_yaw(joints))
    upright = {"left_hip": np.array([0, 0, 1.0]), "right_hip": np.array([0, 0, 0.5])}  # left straight above right
    assert frame.facing_yaw(upright) is None


def test_world_frame_compose():
    rng = np.random.default_rng(5)
    world = frame.WorldFrame(0.7, random_rotation(rng), rng.normal(size=3), True)
    points = rng.normal(size=(20, 3))
    np.testing.assert_allclose(world.apply(points), 0.7 * points @ world.rotation.T + world.translation)
    scaled = world.with_scale(2.5, lift=0.3)
    np.testing.assert_allclose(scaled.apply(points), 2.5 * world.apply(points) + [0, 0, 0.3], atol=1e-12)
    assert scaled.scale == pytest.approx(1.75) and scaled.floor_found
    turned = world.turned(0.8)
    np.testing.assert_allclose(turned.apply(points), world.apply(points) @ frame.yaw_rotation(0.8).T, atol=1e-12)
    np.testing.assert_allclose(world.turned(0.8).turned(-0.3).apply(points), world.turned(0.5).apply(points),
                               atol=1e-12)
    rotation = frame.yaw_rotation(np.pi / 2)
    np.testing.assert_allclose(rotation @ [1, 0, 0], [0, 1, 0], atol=1e-12)  # about z, counter-clockwise
    # A camera carried into the frame with View.transformed sees the frame's points where it saw the old ones.
    view = view_at([2.0, 1.0, 1.5], [0, 0, 0.5])
    near = rng.uniform(-0.3, 0.3, (20, 3)) + [0, 0, 0.5]
    carried = view.transformed(scaled.scale, scaled.rotation, scaled.translation)
    np.testing.assert_allclose(carried.project(scaled.apply(near))[0], view.project(near)[0], atol=1e-8)


# --- hull ----------------------------------------------------------------------------------------------------------

SPHERE_CENTRE, SPHERE_RADIUS = np.array([0.0, 0.0, 0.5]), 0.3


@pytest.fixture(scope="module")
def sphere_views():
    """12 views on a horizontal ring at the sphere's centre height, 2 m from it, and the sphere's exact masks.

    Seen from a ring in the sphere's equatorial plane, each view's cone touches the sphere on a circle; their
    intersection is the sphere up to the polygon the finitely many cones leave round it and a bulge at the
    poles of r / sqrt(1 - (r / d)^2) - r, 0.2% here: the hull is exact to a voxel everywhere."""
    views = ring_views(12, 2.0, [SPHERE_CENTRE[2]], SPHERE_CENTRE)
    return views, [sphere_mask(view, SPHERE_CENTRE, SPHERE_RADIUS) for view in views]


def _sphere_hull(views, masks):
    return hull.visual_hull(views, masks, np.zeros(2), 0.6, 1.2, 60)


def test_visual_hull_of_a_sphere_is_the_sphere(sphere_views):
    views, masks = sphere_views
    carved = _sphere_hull(views, masks)
    assert 0.008 < carved.voxel < 0.015
    radii = np.linalg.norm(carved.vertices - SPHERE_CENTRE, axis=1)
    assert radii.min() > SPHERE_RADIUS - carved.voxel and radii.max() < SPHERE_RADIUS + 1.5 * carved.voxel
    # It contains the sphere: points a voxel under its surface are inside the hull's (closed) surface.
    surface = trimesh.Trimesh(carved.vertices, carved.faces)
    assert surface.is_watertight
    directions = np.random.default_rng(0).normal(size=(500, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    assert surface.contains(SPHERE_CENTRE + (SPHERE_RADIUS - carved.voxel) * directions).all()
    volume = 4 / 3 * np.pi * SPHERE_RADIUS**3
    assert len(carved.voxels) * carved.voxel**3 == pytest.approx(volume, rel=0.06)
    assert abs(surface.volume) == pytest.approx(volume, rel=0.06)


def test_visual_hull_surface_faces_outwards(sphere_views):
    # The triangles' winding is the surface's outside: scan.ply is written with it, the fit reads its normals
    # from it (signed offsets: positive outside) and vertex_colours takes the views a vertex faces by it.
    carved = _sphere_hull(*sphere_views)
    surface = trimesh.Trimesh(carved.vertices, carved.faces, process=False)
    assert surface.volume > 0, "the hull's triangles are wound inwards (negative volume)"
    outwards = (surface.vertex_normals * (carved.vertices - SPHERE_CENTRE)).sum(1) > 0
    assert outwards.mean() > 0.99


def test_visual_hull_surface_takes_the_colours_of_the_views(sphere_views):
    views, masks_ = sphere_views
    carved = _sphere_hull(views, masks_)
    images = [_constant_image((30 + 15 * k, 200 - 10 * k, 90), WIDTH, HEIGHT) for k in range(len(views))]
    colours, seen = colour.vertex_colours(carved.vertices, carved.faces, views, images)
    assert seen.mean() > 0.8  # a ring round the sphere's equator sees all of it but the poles
    # Each vertex's colour is a mix of the views it faces: on the equator, of the nearest few.
    azimuth = np.arctan2(carved.vertices[:, 1] - SPHERE_CENTRE[1], carved.vertices[:, 0] - SPHERE_CENTRE[0])
    facing_view = np.round(azimuth / (2 * np.pi / len(views))).astype(int) % len(views)
    equator = np.abs(carved.vertices[:, 2] - SPHERE_CENTRE[2]) < 0.05
    expected = np.array([image[0, 0] for image in images])[facing_view]
    assert np.median(np.abs(colours[equator].astype(int) - expected[equator]).max(1)) < 20


def test_visual_hull_keeps_what_one_mask_misses(sphere_views):
    views, masks = sphere_views
    poor = [m.copy() for m in masks]
    poor[3][:, : WIDTH // 2] = False  # one view's mask lost the sphere's left half (a detector's miss)
    carved = _sphere_hull(views, poor)
    surface = trimesh.Trimesh(carved.vertices, carved.faces)
    directions = np.random.default_rng(0).normal(size=(500, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    assert surface.contains(SPHERE_CENTRE + (SPHERE_RADIUS - carved.voxel) * directions).all()
    # The same half lost in two opposite views is carved away (the top half of the sphere here).
    poor = [m.copy() for m in masks]
    poor[0][: HEIGHT // 2] = False
    poor[6][: HEIGHT // 2] = False
    carved = _sphere_hull(views, poor)
    assert carved.vertices[:, 2].max() < SPHERE_CENTRE[2] + 2 * carved.voxel


def rod_mask(view, radius, bottom, top) -> np.ndarray:
    """(H, W) bool: pixels whose ray passes within `radius` of the vertical axis x = y = 0 between heights
    `bottom` and `top` (a thin upright rod, its caps ignored)."""
    directions = pixel_rays(view)
    origin = view.center
    flat = directions[..., :2]
    # The ray's point nearest the axis in the ground plane, and its distance from it.
    t = -(flat @ origin[:2]) / np.maximum((flat**2).sum(-1), 1e-12)
    nearest = origin + t[..., None] * directions
    return (t > 0) & (np.hypot(nearest[..., 0], nearest[..., 1]) < radius) & (nearest[..., 2] > bottom) \
        & (nearest[..., 2] < top)


def test_visual_hull_keeps_parts_thinner_than_a_coarse_cell():
    # A ball with a rod out of its top 2.4 cm across: narrower than the coarse pass's 2.5 cm cells, whose centres
    # all miss it (the rod's axis runs along cell corners), so only masks grown by a cell keep it to the fine pass.
    views = ring_views(12, 2.0, [0.5, 0.8], SPHERE_CENTRE)
    masks_ = [sphere_mask(view, SPHERE_CENTRE, 0.2) | rod_mask(view, 0.012, 0.5, 1.0) for view in views]
    carved = hull.visual_hull(views, masks_, np.zeros(2), 0.6, 1.2, 80)
    assert carved.vertices[:, 2].max() == pytest.approx(1.0, abs=2 * carved.voxel)
    rod = carved.voxels[carved.voxels[:, 2] > 0.75]
    assert len(rod) > 0 and np.hypot(rod[:, 0], rod[:, 1]).max() < 0.012 + carved.voxel


def test_visual_hull_none_without_any_person():
    views = ring_views(6, 2.0, [0.5], SPHERE_CENTRE)
    assert hull.visual_hull(views, [np.zeros((HEIGHT, WIDTH), bool)] * 6, np.zeros(2), 0.6, 1.2, 40) is None


def test_consistent_masks_drop_a_blob_one_view_alone_shows(sphere_views):
    views, masks = sphere_views
    blobbed = [m.copy() for m in masks]
    blobbed[2][5:30, 5:30] = True  # a chair in one photo's corner
    assert not masks[2][5:30, 5:30].any()
    carved = _sphere_hull(views, blobbed)
    clean = _sphere_hull(views, masks)
    assert abs(len(carved.voxels) - len(clean.voxels)) < 0.01 * len(clean.voxels)  # the blob carved nothing in
    consistent = hull.consistent_masks(views, blobbed, carved)
    assert not consistent[2][5:30, 5:30].any()
    for before, after in zip(masks, consistent):
        assert not (after & ~before).any()  # only ever takes pixels away
        assert (after & before).sum() >= 0.99 * before.sum()  # and keeps the sphere


# --- colour --------------------------------------------------------------------------------------------------------


def _constant_image(rgb, width=64, height=64) -> np.ndarray:
    return np.broadcast_to(np.array(rgb, np.uint8), (height, width, 3)).copy()


def test_vertex_colours_from_constant_images():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    views = ring_views(8, 3.0, [0.0, 0.6], np.zeros(3), width=64, height=64, focal=100.0)
    colours, seen = colour.vertex_colours(sphere.vertices, sphere.faces, views, [_constant_image((200, 40, 10))] * 8)
    assert colours.dtype == np.uint8 and colours.shape == (len(sphere.vertices), 3)
    assert (colours == (200, 40, 10)).all()
    assert 0.6 < seen.mean() < 1.0  # the bottom pole no view sees squarely: it takes its neighbours' colour
    assert not seen[sphere.vertices[:, 2] < -0.29].any()
    # Two views, two colours: each side takes its own view's colour, the parts between a mix of both.
    two = [view_at([3, 0, 0], [0, 0, 0], width=64, height=64, focal=100.0),
           view_at([0, 3, 0], [0, 0, 0], width=64, height=64, focal=100.0)]
    red, blue = (250, 0, 0), (0, 0, 250)
    colours, seen = colour.vertex_colours(sphere.vertices, sphere.faces, two, [_constant_image(red),
                                                                                 _constant_image(blue)])
    normals = sphere.vertex_normals
    only_first = (normals[:, 0] > 0.5) & (normals[:, 1] < 0.1)
    only_second = (normals[:, 1] > 0.5) & (normals[:, 0] < 0.1)
    both = (normals[:, 0] > 0.4) & (normals[:, 1] > 0.4)
    assert (colours[only_first] == red).all() and (colours[only_second] == blue).all()
    assert ((colours[both, 0] > 40) & (colours[both, 2] > 40)).all()
    assert seen[only_first | only_second | both].all()


def test_vertex_colours_sample_the_image_where_the_vertex_projects():
    # A flat grid facing one camera, an image whose red is 4 x the column and green 4 x the row: each
    # vertex takes the (bilinear) image value at its projection, pixel centres at +0.5.
    u, v = np.meshgrid(np.linspace(-0.3, 0.3, 13), np.linspace(-0.2, 0.2, 9))
    vertices = np.stack([u.ravel(), np.zeros(u.size), v.ravel()], 1)
    index = np.arange(u.size).reshape(u.shape)
    quads = np.stack([index[:-1, :-1], index[:-1, 1:], index[1:, 1:], index[1:, :-1]], -1).reshape(-1, 4)
    faces = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    view = view_at([0, -2.0, 0], [0, 0, 0], width=60, height=48, focal=120.0)
    rows, columns = np.mgrid[0:48, 0:60]
    image = np.stack([4 * columns, 4 * rows, np.full_like(rows, 50)], -1).astype(np.uint8)
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    if (mesh.vertex_normals @ (view.center - vertices).T).mean() < 0:
        faces = faces[:, ::-1]  # the grid faces the camera
    colours, seen = colour.vertex_colours(vertices, faces, [view], [image])
    assert seen.all()
    pixels, _ = view.project(vertices)
    np.testing.assert_allclose(colours[:, 0], 4 * (pixels[:, 0] - 0.5), atol=0.6)  # rounded to integers
    np.testing.assert_allclose(colours[:, 1], 4 * (pixels[:, 1] - 0.5), atol=0.6)
    assert (colours[:, 2] == 50).all()


def test_vertex_colours_hidden_vertex_does_not_take_the_hidden_view():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    wall = trimesh.creation.box(extents=[0.02, 1.2, 1.2])
    wall.apply_translation([1.0, 0.0, 0.0])  # between the first camera and the sphere
    mesh = trimesh.util.concatenate([sphere, wall])
    views = [view_at([3, 0, 0], [0, 0, 0], width=64, height=64, focal=100.0),
             view_at([0, 3, 0], [0, 0, 0], width=64, height=64, focal=100.0)]
    red, blue = (250, 0, 0), (0, 0, 250)
    colours, seen = colour.vertex_colours(mesh.vertices, mesh.faces, views, [_constant_image(red),
                                                                             _constant_image(blue)])
    normals = sphere.vertex_normals
    both = (normals[:, 0] > 0.4) & (normals[:, 1] > 0.4)  # facing both cameras, but the wall hides it from the first
    assert both.sum() > 20
    sphere_colours = colours[: len(sphere.vertices)]
    assert (sphere_colours[both] == blue).all()
    first_only = (normals[:, 0] > 0.5) & (normals[:, 1] < 0.1)
    assert not seen[: len(sphere.vertices)][first_only].any()  # hidden from the only view facing it
    assert (colours[len(sphere.vertices):][wall.vertices[:, 0] > 1.0] == red).all()  # the wall's face is seen


# --- silhouette ----------------------------------------------------------------------------------------------------

# The fit's canonical frame (y up) -> the world frame (z up), with an offset: a wrong composition of to_source
# with the cameras would put the points beside the masks.
TO_SOURCE = np.array([[1.0, 0, 0, 0.1], [0, 0, -1, -0.2], [0, 1, 0, 0.05], [0, 0, 0, 1]])


@pytest.fixture(scope="module")
def sphere_silhouettes():
    views = ring_views(8, 2.0, [0.3, 0.8], SPHERE_CENTRE, width=320, height=240, focal=300.0)
    masks_ = [sphere_mask(view, SPHERE_CENTRE, SPHERE_RADIUS) for view in views]
    return silhouette.Silhouettes.from_views(views, masks_, TO_SOURCE)


def _canonical(world_points) -> torch.Tensor:
    inverse = np.linalg.inv(TO_SOURCE)
    return torch.tensor(world_points @ inverse[:3, :3].T + inverse[:3, 3], dtype=torch.float64)


def _sphere_points(radius, count=2000, seed=0) -> np.ndarray:
    directions = np.random.default_rng(seed).normal(size=(count, 3))
    return SPHERE_CENTRE + radius * directions / np.linalg.norm(directions, axis=1, keepdims=True)


def test_silhouette_outside_is_zero_inside_and_grows_outside(sphere_silhouettes):
    sil = sphere_silhouettes
    assert len(sil) == 8
    assert float(sil.outside(_canonical(_sphere_points(0.9 * SPHERE_RADIUS)))) < 1e-6
    losses = [float(sil.outside(_canonical(_sphere_points(factor * SPHERE_RADIUS)))) for factor in (1.2, 1.5, 2.0)]
    assert 0.5 < losses[0] < losses[1] < losses[2]
    # Out of the frame altogether is outside too (not the border's value alone).
    far = float(sil.outside(_canonical(SPHERE_CENTRE + np.array([[0, 0, 3.0]]))))
    assert far > losses[2]


def test_silhouette_outside_the_frame_is_outside_the_mask():
    # The mask reaches the image's left border: a point just beyond that border is still outside the mask,
    # and more so the farther out it is, though the border pixels it would sample are the person's.
    view = view_at([0, -2.0, 0.0], [0, 0, 0.0], width=200, height=100, focal=200.0)
    mask = np.zeros((100, 200), bool)
    mask[:, :100] = True
    sil = silhouette.Silhouettes.from_views([view], [mask], np.eye(4))
    inside = float(sil.outside(torch.tensor([[-0.3, 0.0, 0.0]], dtype=torch.float64)))  # 30 px in from the edge
    beyond = [float(sil.outside(torch.tensor([[x, 0.0, 0.0]], dtype=torch.float64))) for x in (-1.1, -1.2)]
    assert inside < 1e-6
    assert 0 < beyond[0] < beyond[1]


def test_silhouette_coverage_drops_as_points_cover_the_mask(sphere_silhouettes):
    sil = sphere_silhouettes
    surface = _sphere_points(SPHERE_RADIUS, 3000)
    whole = float(sil.coverage(_canonical(surface), np.random.default_rng(0)))
    half = float(sil.coverage(_canonical(surface[surface[:, 2] > SPHERE_CENTRE[2]]), np.random.default_rng(0)))
    speck = float(sil.coverage(_canonical(surface[:5]), np.random.default_rng(0)))
    assert whole < 0.2 * half and half < speck
    assert whole < 0.5  # cm^2: the sampled mask pixels are within a few millimetres of a projected point


def test_silhouette_gradients(sphere_silhouettes):
    sil = sphere_silhouettes
    points = _canonical(_sphere_points(1.4 * SPHERE_RADIUS, 500)).requires_grad_(True)
    loss = sil.outside(points)
    loss.backward()
    assert torch.isfinite(points.grad).all() and points.grad.abs().sum() > 0
    with torch.no_grad():
        stepped = points - 1e-3 * points.grad / points.grad.norm(dim=1, keepdim=True).clamp_min(1e-12)
        assert float(sil.outside(stepped)) < float(loss)  # the gradient points back into the masks
    points = _canonical(_sphere_points(0.5 * SPHERE_RADIUS, 300)).requires_grad_(True)
    sil.coverage(points, np.random.default_rng(0)).backward()
    assert torch.isfinite(points.grad).all() and points.grad.abs().sum() > 0


# --- masks ---------------------------------------------------------------------------------------------------------


def _photo(name, width=80, height=60) -> photos.Photo:
    return photos.Photo(name=name, image=np.zeros((height, width, 3), np.uint8), focal_px=None,
                        camera_key=("", "", None, (width, height)), scale=1.0, file_size=(width, height))


def test_user_masks_read_and_resize(tmp_path):
    mask = np.zeros((120, 160), np.uint8)
    mask[30:90, 40:80] = 255
    mask[30:90, 80:120] = 100  # grey: under half-way to white, not the person
    Image.fromarray(mask).save(tmp_path / "a.png")
    Image.fromarray(mask).convert("RGB").save(tmp_path / "b.jpg", quality=95)
    read = masks.user_masks(tmp_path, [_photo("a.jpg"), _photo("b.JPG")])  # stems match, sizes are the photos'
    for found in read:
        assert found.shape == (60, 80) and found.dtype == bool
        assert found[15:45, 20:40].all() and found.sum() == pytest.approx(30 * 20, abs=30)
        assert not found[15:45, 42:60].any()


def test_user_masks_errors(tmp_path):
    with pytest.raises(InputError, match="--masks .*no such folder"):
        masks.user_masks(tmp_path / "missing", [_photo("a.jpg")])
    Image.fromarray(np.full((60, 80), 255, np.uint8)).save(tmp_path / "a.png")
    with pytest.raises(InputError, match=r"no mask for b\.jpg \(expected b\.png\)"):
        masks.user_masks(tmp_path, [_photo("a.jpg"), _photo("b.jpg")])
    (tmp_path / "b.png").write_text("not an image")
    with pytest.raises(InputError, match="b.png: not a readable mask image"):
        masks.user_masks(tmp_path, [_photo("a.jpg"), _photo("b.jpg")])


def test_check_person_seen():
    person = np.zeros((100, 100), bool)
    person[20:80, 40:60] = True  # 12% of the image
    speck = np.zeros((100, 100), bool)
    speck[0:5, 0:5] = True  # 0.25%: no person
    masks.check_person_seen([person, person, speck, speck], list("abcd"), "test")  # half empty: accepted
    with pytest.raises(InputError, match=r"no person found in 3 of 4 photos \(person detector\)"):
        masks.check_person_seen([person, speck, speck, speck], list("abcd"), "person detector")


def test_similarity_transform_recovers_a_known_similarity():
    rng = np.random.default_rng(3)
    source = rng.normal(size=(30, 3))
    rotation = Rotation.from_rotvec([0.3, -1.1, 0.7]).as_matrix()
    target = 2.5 * source @ rotation.T + np.array([1.0, -2.0, 0.5])
    scale, R, t = similarity_transform(source, target)
    assert scale == pytest.approx(2.5, rel=1e-9)
    assert np.allclose(R, rotation, atol=1e-9) and np.allclose(t, [1.0, -2.0, 0.5], atol=1e-9)
    mirrored = target * np.array([1.0, 1.0, -1.0])  # no rotation makes a mirror image: R stays a rotation
    assert np.linalg.det(similarity_transform(source, mirrored)[1]) == pytest.approx(1.0)
