"""Tests for `smplicit-fit photos`: one small synthetic photo set (12 views, 480 x 640) end to end, and bad photo
sets, each refused with one line before any fitting and without leaving an output folder behind."""
import json
import shutil
import time

import numpy as np
import pytest
import trimesh
from PIL import Image
from scipy import ndimage

from smplicit_fit.cli.main import main
from smplicit_fit.fitting import fit_photos
from smplicit_fit.fitting.recipe import (
    BodyStage,
    ChooseStage,
    ExtractStage,
    HairStage,
    OptimisedStage,
    SegmentStage,
    load_recipe,
)
from smplicit_fit.geometry.transforms import similarity_transform
from smplicit_fit.outfit import Outfit
from smplicit_fit.wardrobe import photos, scans

from .mesh_checks import validator_problems

# A coarser scan than the CLI's (the photos do not depend on how fine it is), rendered small.
QUICK_SCAN = scans.ScanOptions(noise=0.0, holes=0, views=12, ray_spacing=0.008, poisson_depth=7,
                               target_vertices=10_000)
OPTIONS = photos.PhotoOptions(views=12, long_side=640, scan=QUICK_SCAN)
VIEWS = OPTIONS.views
PERSON_SEED = [0, 3, 0]
REFUSED_WITHIN_S = 20.0  # a bad photo set is refused before any fitting: well under the fit's minute


@pytest.fixture(scope="module")
def photo_sets(anny_body, tmp_path_factory):
    """Folder with person/ (a photo set, `write_photo_set` layout), empty/ (the same room and cameras without
    the person), other/ (the same person in another room, with another look and other cameras) and mixed/
    (the first half of person's photos with the second half of other's)."""
    root = tmp_path_factory.mktemp("photo-sets")
    rng = np.random.default_rng(PERSON_SEED)
    scan = scans.make_scan(anny_body, rng, QUICK_SCAN)
    after_scan = rng.bit_generator.state
    photos.write_photo_set(root / "person", scan, photos.render_views(scan, OPTIONS, rng), anny_body.name,
                           seed=PERSON_SEED)
    rng = np.random.default_rng()
    rng.bit_generator.state = after_scan  # the same cameras and look as person/
    with pytest.MonkeyPatch.context() as patch:  # every ray misses the person
        patch.setattr(photos._Subject, "cast", lambda self, origin, directions: (
            np.full(len(directions), np.inf, np.float32), np.zeros(len(directions), np.int64),
            np.zeros((len(directions), 3), np.float32)))
        photos.write_photo_set(root / "empty", scan, photos.render_views(scan, OPTIONS, rng), anny_body.name)
    photos.write_photo_set(root / "other", scan, photos.render_views(scan, OPTIONS, np.random.default_rng([0, 3, 9])),
                           anny_body.name)
    (root / "mixed").mkdir()
    for k in range(VIEWS):
        source, prefix = ("person", "a") if k < VIEWS // 2 else ("other", "b")
        shutil.copy(root / source / "images" / f"view_{k:03d}.jpg", root / "mixed" / f"{prefix}_view_{k:03d}.jpg")
    return root


def _quick_recipe(path) -> str:
    """The shipped photos-fast recipe, every stage kept, with far fewer iterations and points (about a minute on
    2 cores instead of four): the end-to-end test checks the photos path, not the fit's accuracy. Written
    as an outfit.json's recorded recipe, which --recipe reads."""
    recipe = load_recipe("photos-fast")
    recipe.max_points = 20_000
    for stage in recipe.stages:
        if isinstance(stage, BodyStage):
            stage.iterations, stage.points = max(2, stage.iterations // 3), min(stage.points, 1500)
        elif isinstance(stage, OptimisedStage):
            stage.iterations, stage.points = max(2, stage.iterations // 6), min(stage.points, 800)
        elif isinstance(stage, SegmentStage):
            stage.lower_iterations, stage.lower_points = 6, 1000
        elif isinstance(stage, HairStage):
            stage.iterations, stage.points = 6, 1000
        elif isinstance(stage, ChooseStage):
            stage.start_points = 1000
        elif isinstance(stage, ExtractStage):
            stage.resolution = 64
    path.write_text(json.dumps({"recipe": recipe.record()}))
    return str(path)


@pytest.fixture(scope="module")
def fitted(photo_sets, tmp_path_factory):
    """The outfit folder of `smplicit-fit photos person/images --height <truth>`, masks found by MediaPipe."""
    pytest.importorskip("mediapipe")
    root = tmp_path_factory.mktemp("photos-fit")
    _, record = photos.read_cameras(photo_sets / "person")
    out = root / "outfit"
    argv = ["photos", str(photo_sets / "person" / "images"), "--out", str(out), "--recipe",
            _quick_recipe(root / "recipe.json"), "--height", str(record["subject_height"]), "--quiet"]
    assert main(argv) == 0
    return out


def _registered(out):
    """pycolmap images of out/sfm by photo stem, and the model."""
    import pycolmap

    model = pycolmap.Reconstruction(str(out / "sfm"))
    return {image.name.split(".")[0]: image for image in model.images.values()}, model


def _vertices(path) -> np.ndarray:
    return np.asarray(trimesh.load(path, process=False).vertices)


@pytest.mark.slow
def test_photos_writes_the_outfit_folder(fitted):
    out = fitted
    info = json.loads((out / "outfit.json").read_text())
    classes = [g["class"] for g in info["garments"]]
    assert classes, "no garment fitted"
    expected = ["outfit.json", "body.ply", "canonical/body.ply", "avatar.glb", "preview.png", "labels.npy", "scan.ply",
                "sfm/cameras.txt", "sfm/images.txt", "sfm/points3D.txt"]
    expected += [f"{c}.ply" for c in classes] + [f"canonical/{c}.ply" for c in classes]
    expected += [f"masks/view_{k:03d}.png" for k in range(VIEWS)]
    for name in expected:
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    assert not list(out.parent.glob(".outfit.partial-*"))
    outfit = Outfit.load(str(out))
    assert sorted(g.cls for g in outfit.garments) == sorted(classes)
    assert len(np.load(out / "labels.npy")) == len(_vertices(out / "scan.ply"))
    with Image.open(out / "masks" / "view_000.png") as mask:
        assert mask.size == (480, 640)


@pytest.mark.slow
def test_photos_avatar_passes_the_gltf_validator(fitted):
    assert validator_problems(fitted / "avatar.glb") == []


@pytest.mark.slow
def test_photos_summary_in_outfit_json(fitted, photo_sets):
    out = fitted
    _, record = photos.read_cameras(photo_sets / "person")
    summary = json.loads((out / "outfit.json").read_text())["photos"]
    assert summary["photos"] == VIEWS and summary["registered"] == VIEWS
    assert summary["scale_from"] == "height" and summary["height_m"] == pytest.approx(record["subject_height"])
    assert summary["masks"] == "detected" and summary["floor_found"] is True
    assert 0 < summary["mean_reprojection_px"] < 1.0
    assert summary["working_size"] == [480, 640]
    assert summary["focal_px"] == pytest.approx(record["views"][0]["K"][0][0], rel=0.02)  # EXIF prior, refined
    assert {"read", "features", "matching", "mapping", "masks", "dense", "colour"} <= set(summary["seconds"])


@pytest.mark.slow
def test_photos_cameras_match_the_truth(fitted, photo_sets):
    out = fitted
    cameras, record = photos.read_cameras(photo_sets / "person")
    images, model = _registered(out)
    assert model.num_reg_images() == VIEWS and sorted(images) == [f"view_{k:03d}" for k in range(VIEWS)]
    stems = sorted(images)
    found = np.array([images[s].projection_center() for s in stems])
    truth = np.array([cameras[int(s[-3:])].center for s in stems])
    scale, rotation, translation = similarity_transform(found, truth)
    height = record["subject_height"]
    assert np.linalg.norm(scale * found @ rotation.T + translation - truth, axis=1).max() < 0.01 * height
    assert abs(scale - 1) < 0.03  # metres, from --height
    # The outfit's frame is the truth's (y up, the person facing +z) turned to z up, the person facing -y ...
    assert rotation @ [0, 0, 1.0] @ [0, 1.0, 0] > np.cos(np.radians(2))
    assert rotation @ [0, -1.0, 0] @ [0, 0, 1.0] > np.cos(np.radians(20))
    # ... with the floor at z = 0 (every camera at its true height over the floor) ...
    np.testing.assert_allclose(found[:, 2], truth[:, 1] - record["floor_y"], atol=0.03)  # measured: within 1.3 cm
    # ... and the person standing on the origin.
    person = _vertices(photo_sets / "person" / "truth" / "scan" / "scan.ply")
    middle = (person.min(0) + person.max(0)) / 2
    assert np.hypot(*(translation - middle)[[0, 2]]) < 0.05


@pytest.mark.slow
def test_photos_body_stands_on_the_floor(fitted, photo_sets):
    out = fitted
    _, record = photos.read_cameras(photo_sets / "person")
    body = _vertices(out / "body.ply")
    assert abs(body[:, 2].min()) < 0.05
    assert body[:, 2].max() == pytest.approx(record["subject_height"], rel=0.1)
    scan = _vertices(out / "scan.ply")
    assert abs(scan[:, 2].min()) < 0.01 and scan[:, 2].max() == pytest.approx(record["subject_height"], rel=0.01)


def _mask_distance_px(out, image, camera, vertices) -> np.ndarray:
    """Distance (N,) in pixels from where each vertex projects in a view to that view's masks/ PNG (0 inside)."""
    pose = image.cam_from_world()
    in_camera = vertices @ np.asarray(pose.rotation.matrix()).T + np.asarray(pose.translation)
    pixels = np.asarray(camera.img_from_cam(in_camera))
    mask = np.asarray(Image.open(out / "masks" / f"{image.name.split('.')[0]}.png")) > 127
    distance = ndimage.distance_transform_edt(~mask)
    column = np.clip(np.floor(pixels[:, 0]).astype(int), 0, mask.shape[1] - 1)
    row = np.clip(np.floor(pixels[:, 1]).astype(int), 0, mask.shape[0] - 1)
    return distance[row, column]


@pytest.mark.slow
def test_photos_cameras_line_up_with_the_fit(fitted):
    out = fitted
    images, model = _registered(out)
    scan, body = _vertices(out / "scan.ply"), _vertices(out / "body.ply")
    scan_within, body_within = [], []
    for image in images.values():
        camera = model.cameras[image.camera_id]
        # The surface the fit was made to lies in the masks up to their rims: within 2 px of them. (Measured:
        # 94-100% a view; the scan shifted 5 cm or scaled by 5% gives 72-83% on average.)
        scan_within.append((_mask_distance_px(out, image, camera, scan) <= 2).mean())
        # The fitted body lies inside the person's silhouette but for the hands and feet a short fit leaves
        # a few centimetres off (5 px: 2.6 cm at 2.5 m).
        body_within.append((_mask_distance_px(out, image, camera, body) <= 5).mean())
    assert min(scan_within) > 0.9 and np.mean(scan_within) > 0.95, np.round(scan_within, 3)
    assert min(body_within) > 0.75 and np.mean(body_within) > 0.85, np.round(body_within, 3)


@pytest.mark.slow
def test_photos_colours(fitted):
    out = fitted
    body = trimesh.load(out / "body.ply", process=False)
    colours = np.asarray(body.visual.vertex_colors)[:, :3]
    assert len(colours) == len(body.vertices) and len(np.unique(colours, axis=0)) > 1
    scan = trimesh.load(out / "scan.ply", process=False)
    scan_colours = np.asarray(scan.visual.vertex_colors)[:, :3]
    # Each vertex is coloured from the photos that see it (textured clothes: colours nearly all distinct),
    # not copied from a few seen neighbours.
    assert len(np.unique(scan_colours, axis=0)) > 0.2 * len(scan_colours)
    assert scan.volume > 0, "scan.ply's triangles are wound inwards (negative volume)"


@pytest.mark.slow
def test_photos_same_seed_same_reconstruction(fitted, photo_sets, tmp_path):
    """The end-to-end run is over 40 s: the same seed is checked to give the same person surface, masks and
    cameras from reconstruct_person as the CLI wrote."""
    from smplicit_fit.photogrammetry.reconstruct import ReconstructionOptions, reconstruct_person

    out = fitted
    _, record = photos.read_cameras(photo_sets / "person")
    options = ReconstructionOptions(height=record["subject_height"], seed=0)
    again = reconstruct_person(photo_sets / "person" / "images", str(tmp_path), options)
    images, _ = _registered(out)
    for view in again.views:
        image = images[view.name.split(".")[0]]
        np.testing.assert_allclose(image.projection_center(), view.center, atol=1e-6, err_msg=view.name)
    np.testing.assert_allclose(again.vertices, _vertices(out / "scan.ply"), atol=1e-6)
    for photo, mask in zip(again.photos, again.masks):
        written = np.asarray(Image.open(out / "masks" / f"{photo.name.split('.')[0]}.png")) > 127
        assert (written == mask).all(), photo.name


def test_run_sfm_same_seed_same_cameras(photo_sets, tmp_path):
    """Structure from motion as the CLI runs it (--jobs 2, --seed 0) twice on the same photos: the same model."""
    from smplicit_fit.photogrammetry.photos import read_photos
    from smplicit_fit.photogrammetry.sfm import SfmOptions, run_sfm

    photo_list = read_photos(photo_sets / "person" / "images")
    runs = [run_sfm(photo_list, str(tmp_path / name), SfmOptions(threads=2, seed=0)) for name in ("a", "b")]
    assert [v.name for v in runs[0].views] == [v.name for v in runs[1].views] == [p.name for p in photo_list]
    assert len(runs[0].points) == len(runs[1].points)
    for first, second in zip(runs[0].views, runs[1].views):
        np.testing.assert_array_equal(first.center, second.center, err_msg=first.name)
        np.testing.assert_array_equal(first.K, second.K, err_msg=first.name)


# --- bad inputs ----------------------------------------------------------------------------------------------------


def _refused(argv, out, capsys, monkeypatch) -> str:
    """The one-line error of `smplicit-fit photos ...argv --out out`, checked to come before any fitting and to
    leave neither `out` nor a hidden staging folder beside it."""
    def no_fit(*args, **kwargs):
        raise AssertionError("a bad photo set reached the fit")

    monkeypatch.setattr(fit_photos, "fit_scan", no_fit)
    capsys.readouterr()
    started = time.perf_counter()
    assert main(["photos", *argv, "--out", str(out), "--quiet"]) == 1
    assert time.perf_counter() - started < REFUSED_WITHIN_S
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("smplicit-fit photos: error: "), lines
    assert not out.exists()
    assert not list(out.parent.glob(f".{out.name}.partial-*"))
    return lines[0]


def _jpeg(path, seed=0, size=(320, 240)):
    pixels = np.random.default_rng(seed).integers(0, 255, (size[1], size[0], 3), dtype=np.uint8)
    Image.fromarray(pixels).save(path, quality=90)


def test_refuses_an_empty_folder(tmp_path, capsys, monkeypatch):
    (tmp_path / "photos").mkdir()
    assert "no photos" in _refused([str(tmp_path / "photos")], tmp_path / "out", capsys, monkeypatch)


def test_refuses_a_missing_folder(tmp_path, capsys, monkeypatch):
    assert "no such folder" in _refused([str(tmp_path / "nowhere")], tmp_path / "out", capsys, monkeypatch)


def test_refuses_two_photos(tmp_path, capsys, monkeypatch):
    (tmp_path / "photos").mkdir()
    for k in range(2):
        _jpeg(tmp_path / "photos" / f"p{k}.jpg", seed=k)
    message = _refused([str(tmp_path / "photos")], tmp_path / "out", capsys, monkeypatch)
    assert "2 photo(s)" in message and "at least 3" in message


@pytest.mark.parametrize("kind", ["text-jpg", "txt-only", "truncated-jpg"])
def test_refuses_files_that_are_not_images(kind, tmp_path, capsys, monkeypatch):
    folder = tmp_path / "photos"
    folder.mkdir()
    for k in range(4):
        if kind == "text-jpg":
            (folder / f"p{k}.jpg").write_text("these are holiday notes, not a photo")
        elif kind == "txt-only":
            (folder / f"p{k}.txt").write_text("notes")
        else:
            _jpeg(folder / f"p{k}.jpg", seed=k)
    if kind == "truncated-jpg":
        data = (folder / "p2.jpg").read_bytes()
        (folder / "p2.jpg").write_bytes(data[: len(data) // 3])
    message = _refused([str(folder)], tmp_path / "out", capsys, monkeypatch)
    assert ("no photos" if kind == "txt-only" else "not a readable image") in message


@pytest.mark.parametrize("argv, words", [(["--height", "0.3"], "--height"), (["--height", "3.1"], "--height"),
                                          (["--max-size", "100"], "--max-size"), (["--jobs", "0"], "--jobs")])
def test_refuses_options_out_of_range(argv, words, photo_sets, tmp_path, capsys, monkeypatch):
    message = _refused([str(photo_sets / "person" / "images"), *argv], tmp_path / "out", capsys, monkeypatch)
    assert words in message


def test_refuses_an_existing_outfit_folder(photo_sets, tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    monkeypatch.setattr(fit_photos, "fit_scan", lambda *a, **k: pytest.fail("reached the fit"))
    assert main(["photos", str(photo_sets / "person" / "images"), "--out", str(out), "--quiet"]) == 1
    assert "already exists" in capsys.readouterr().err
    assert (out / "keep.txt").read_text() == "mine"


def test_refuses_a_room_without_a_person(photo_sets, tmp_path, capsys, monkeypatch):
    pytest.importorskip("mediapipe")
    with Image.open(photo_sets / "empty" / "images" / "view_000.jpg") as photo:
        assert np.asarray(photo).std() > 10  # a textured room, which structure from motion registers
    message = _refused([str(photo_sets / "empty" / "images")], tmp_path / "out", capsys, monkeypatch)
    assert "no person found" in message


def test_refuses_two_scenes_mixed(photo_sets, tmp_path, capsys, monkeypatch):
    message = _refused([str(photo_sets / "mixed")], tmp_path / "out", capsys, monkeypatch)
    assert "separate scenes" in message or "registered only" in message


def test_refuses_masks_missing_one_photo(photo_sets, tmp_path, capsys, monkeypatch):
    masks = tmp_path / "masks"
    shutil.copytree(photo_sets / "person" / "truth" / "masks", masks)
    (masks / "view_005.png").unlink()
    message = _refused([str(photo_sets / "person" / "images"), "--masks", str(masks)], tmp_path / "out", capsys,
                       monkeypatch)
    assert "no mask for view_005.jpg" in message
