"""Tests for smplicit_fit.wardrobe.photos: synthetic photo sets (cameras, texture, ground truth) and
`smplicit-fit wardrobe --photos`."""
import json

import numpy as np
import pytest
import trimesh
from PIL import Image
from scipy.ndimage import binary_dilation

from smplicit_fit.cli.main import main
from smplicit_fit.garment_classes import IGNORE_LABEL, LABELS
from smplicit_fit.wardrobe import photos, scans

# A coarser scan than the CLI's (4 s instead of 20): the photos do not depend on how fine it is.
QUICK_SCAN = scans.ScanOptions(noise=0.0, holes=0, views=12, ray_spacing=0.008, poisson_depth=7,
                               target_vertices=10_000)
VIEWS, SIZE = 6, 400  # 300 x 400 photos


@pytest.fixture(scope="module")
def quick_scan(anny_body):
    return scans.make_scan(anny_body, np.random.default_rng([0, 3, 0]), QUICK_SCAN)


@pytest.fixture(scope="module")
def runs(quick_scan, tmp_path_factory):
    """Output folders of `wardrobe --photos 1` run with seeds 0 ("a"), 0 ("b") and 1 ("c"), the person's scan
    being the quick one (so that seeds change only the cameras and the look)."""
    root = tmp_path_factory.mktemp("photos")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(scans, "make_scan", lambda body, rng, options=None: quick_scan)
        for name, seed in (("a", 0), ("b", 0), ("c", 1)):
            argv = ["wardrobe", "--photos", "1", "--views", str(VIEWS), "--size", str(SIZE), "--seed", str(seed),
                    "--jobs", "1", "--quiet", "--out", str(root / name)]
            assert main(argv) == 0
    return root


def _views(set_dir):
    cameras, record = photos.read_cameras(set_dir)
    masks = [np.asarray(Image.open(set_dir / "truth" / "masks" / f"view_{k:03d}.png")) for k in range(len(cameras))]
    labels = [np.asarray(Image.open(set_dir / "truth" / "labels" / f"view_{k:03d}.png")) for k in range(len(cameras))]
    return cameras, record, masks, labels


def test_layout(runs):
    out = runs / "a"
    index = json.loads((out / "index.json").read_text())
    assert index["seed"] == 0 and index["views"] == VIEWS and index["size"] == SIZE
    assert [s["name"] for s in index["sets"]] == ["set_000"]
    assert (out / "photos.png").stat().st_size > 0
    set_dir = out / "set_000"
    names = sorted(p.name for p in (set_dir / "images").iterdir())
    assert names == [f"view_{k:03d}.jpg" for k in range(VIEWS)]
    for k in range(VIEWS):
        for folder in ("masks", "labels"):
            image = Image.open(set_dir / "truth" / folder / f"view_{k:03d}.png")
            assert image.mode == "L" and image.size == (300, 400)
    with Image.open(set_dir / "images" / "view_000.jpg") as photo:
        assert photo.format == "JPEG" and photo.mode == "RGB" and photo.size == (300, 400)
    for name in ("scan.ply", "truth.npz", "outfit.json"):
        assert (set_dir / "truth" / "scan" / name).stat().st_size > 0
    record = json.loads((set_dir / "truth" / "cameras.json").read_text())
    assert {"width", "height", "frame", "floor_y", "subject_height", "views"} <= set(record)
    assert (record["width"], record["height"]) == (300, 400)
    assert set(record["views"][0]) == {"image", "K", "R", "t", "center"}
    assert 1.3 < record["subject_height"] < 2.1


def test_same_seed_same_bytes(runs):
    files = sorted(p.relative_to(runs / "a") for p in (runs / "a").rglob("*") if p.is_file())
    assert len(files) == 3 * VIEWS + 6  # photos, masks, labels; cameras, the scan's 3 files, index, contact sheet
    for name in files:
        assert (runs / "a" / name).read_bytes() == (runs / "b" / name).read_bytes(), name
    other = [(runs / "a" / "set_000" / "images" / f"view_{k:03d}.jpg").read_bytes()
             != (runs / "c" / "set_000" / "images" / f"view_{k:03d}.jpg").read_bytes() for k in range(VIEWS)]
    assert all(other)


def test_cameras_project_the_scan_into_the_mask(runs):
    set_dir = runs / "a" / "set_000"
    cameras, record, masks, _ = _views(set_dir)
    vertices = np.asarray(trimesh.load(set_dir / "truth" / "scan" / "scan.ply", process=False).vertices)
    middle = (vertices.min(0) + vertices.max(0)) / 2
    for camera, view, mask in zip(cameras, record["views"], masks):
        R, t = camera.R, camera.t
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-9) and np.linalg.det(R) > 0
        assert np.allclose(view["center"], -R.T @ t, atol=1e-9)
        assert R[1] @ [0, 1, 0] < -0.9  # image y (down) is about world down
        assert np.isclose(camera.K[0, 2], 150) and np.isclose(camera.K[1, 2], 200)
        uv, depth = camera.project(vertices)
        assert (depth > 1.5).all() and (depth < 3.5).all()
        pixel = np.floor(uv).astype(int)
        in_frame = (pixel >= 0).all(1) & (pixel < [300, 400]).all(1)
        assert in_frame.all()  # the whole person is in view
        # The silhouette is where the mesh projects: every vertex, seen or not, lands in it (up to a pixel).
        inside = binary_dilation(mask > 0, iterations=1)[pixel[:, 1], pixel[:, 0]]
        assert inside.mean() > 0.97
        # Looked at near its middle, filling a good part of the frame, not touching its edges.
        centre_uv, _ = camera.project(middle[None])
        assert np.abs(centre_uv[0] - [150, 200]).max() < 40
        share = (mask > 0).mean()
        assert 0.03 < share < 0.3
        rows = np.flatnonzero((mask > 0).any(1))
        assert rows.min() > 4 and rows.max() < 395 and rows.max() - rows.min() > 0.4 * 400


def test_exif_focal_gives_k(runs):
    set_dir = runs / "a" / "set_000"
    cameras, _ = photos.read_cameras(set_dir)
    for k, camera in enumerate(cameras):
        path = set_dir / "images" / f"view_{k:03d}.jpg"
        assert abs(photos.exif_focal_pixels(path) / camera.K[0, 0] - 1) < 0.01
        with Image.open(path) as photo:
            exif = photo.getexif()
            assert exif[0x010F] == "smplicit-fit" and exif[0x0110] == "synthetic"
            focal_mm = float(exif.get_ifd(0x8769)[0x920A])
        assert 3 < focal_mm < 6  # a phone's
    assert np.allclose([c.K for c in cameras], cameras[0].K)  # one focal length for all views


def test_labels_are_the_scans_classes(runs, quick_scan):
    _, _, masks, labels = _views(runs / "a" / "set_000")
    seen = set()
    for mask, label in zip(masks, labels):
        assert ((label == IGNORE_LABEL) == (mask == 0)).all()
        seen |= set(np.unique(label[mask > 0]).tolist())
    counts = np.bincount(quick_scan.labels, minlength=len(LABELS))
    assert {c for c in range(len(counts)) if counts[c] > 0.01 * len(quick_scan.labels)} <= seen
    assert seen <= set(np.flatnonzero(counts).tolist())


def test_photos_are_textured(runs):
    set_dir = runs / "a" / "set_000"
    _, _, _, labels = _views(set_dir)
    with Image.open(set_dir / "images" / "view_000.jpg") as photo:
        grey = np.asarray(photo.convert("L"), np.float32)
    # Contrast between neighbouring pixels of one surface: what SIFT needs.
    step = np.abs(np.diff(grey, axis=1))
    label = labels[0][:, 1:]
    same = label == labels[0][:, :-1]
    garment = same & (label != LABELS["skin"]) & (label != IGNORE_LABEL)
    assert step[garment].mean() > 4 and step[same & (label == IGNORE_LABEL)].mean() > 4


def test_skin_is_less_textured_than_garments():
    look = photos.SceneLook(np.random.default_rng(0), photos.Stage(0.0, np.zeros(2), 4.5))
    grid = np.arange(0, 0.2, 0.002, dtype=np.float32)
    points = np.stack(np.meshgrid(grid, grid, [0.1], indexing="ij"), -1).reshape(-1, 3)  # a 20 cm patch
    footprint = np.full(len(points), 0.001, np.float32)
    variation = {}
    for name, label in LABELS.items():
        brightness = look.subject(points, np.full(len(points), label, np.uint8), footprint).mean(1)
        variation[name] = brightness.std() / brightness.mean()
    garments = [variation[name] for name in LABELS if name != "skin"]
    assert min(garments) > 0.15
    assert 0.02 < variation["skin"] < 0.5 * min(garments)


def test_ring_cameras():
    options = photos.PhotoOptions(views=30, rings=3)
    vertices = np.random.default_rng(0).uniform([-0.3, 0.0, -0.15], [0.3, 1.75, 0.15], (500, 3))
    cameras = photos.ring_cameras(vertices, options, np.random.default_rng(1))
    assert len(cameras) == 30
    centres = np.array([c.center for c in cameras])
    heights = np.sort(centres[:, 1])
    assert 0.9 < heights[0] and heights[-1] < 1.8
    assert heights[9] + 0.2 < heights[10] and heights[19] + 0.2 < heights[20]  # three rings
    distance = np.hypot(centres[:, 0], centres[:, 2])
    assert (distance > 2.1).all() and (distance < 3.3).all()
    azimuth = np.sort(np.arctan2(centres[:, 0], centres[:, 2]))
    gaps = np.diff(np.concatenate([azimuth, azimuth[:1] + 2 * np.pi]))
    assert gaps.max() < 2 * np.pi / 10  # no side left out


def test_value_noise():
    noise = photos.ValueNoise(np.random.default_rng(0))
    points = np.random.default_rng(1).uniform(-1, 1, (20_000, 3)).astype(np.float32)
    values = noise.octave3(points, 0.01, 0)
    assert values.dtype == np.float32 and values.min() >= 0 and values.max() <= 1
    fine = np.full(len(points), 1e-4, np.float32)
    fbm = noise.fbm(points, photos.SUBJECT_CELLS, fine)
    assert abs(fbm.mean()) < 0.1 and 0.6 < fbm.std() < 1.4
    assert np.array_equal(fbm, photos.ValueNoise(np.random.default_rng(0)).fbm(points, photos.SUBJECT_CELLS, fine))
    far = np.full(len(points), 0.1, np.float32)  # every cell under a pixel: faded out, no aliasing
    assert np.abs(noise.fbm(points, photos.SUBJECT_CELLS, far)).max() == 0


@pytest.mark.parametrize("size", ["100", "2001"])
def test_bad_size_is_one_line(size, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["wardrobe", "--photos", "1", "--size", size, "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert "--size" in err and len(err.splitlines()) == 1
    assert not out.exists()
