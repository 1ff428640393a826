"""End-to-end scan fitting on tiny synthetic scans with a short recipe (tests/data/tiny.toml)."""
import dataclasses
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch
import trimesh

from smplicit_fit.errors import InputError
from smplicit_fit.fitting.fit import fit_scan
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.garment_classes import LABELS
from smplicit_fit.garments import precision
from smplicit_fit.garments.generate import GarmentMesh, pose_mesh
from smplicit_fit.garments.model import load_garment_model
from smplicit_fit.outfit import Outfit, validate_folder
from smplicit_fit.scans import read_scan, write_scan_ply
from smplicit_fit.wardrobe import scans
from smplicit_fit.wardrobe.scan_folder import write_scan_folder

from .mesh_checks import validator_problems

pytestmark = pytest.mark.slow  # every test here fits a scan (the module's fixtures share one fit)

TINY = os.path.join(os.path.dirname(__file__), "data", "tiny.toml")
OPTIONS = scans.ScanOptions(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=12000, holes=1, noise=0.001,
                            shoes_probability=0.0, hair_probability=0.0, two_layers_probability=0.0,
                            skirt_probability=0.0)


@pytest.fixture(scope="module")
def scan_folder(anny_body, tmp_path_factory):
    folder = tmp_path_factory.mktemp("scan") / "scan_000"
    scan = scans.make_scan(anny_body, np.random.default_rng(21), OPTIONS)
    write_scan_folder(folder, scan, anny_body.name, seed=[21])
    return folder


@pytest.fixture(scope="module")
def fitted(scan_folder):
    return fit_scan(str(scan_folder / "scan.ply"), recipe=TINY, seed=0)


def _assert_both_garments_fitted(outfit):
    """Upper and pants, each garment's error well below its start and the scan near its surface."""
    assert {g.cls for g in outfit.garments} == {"upper", "pants"}
    for garment in outfit.garments:
        m = garment.metrics
        assert m["surface_mm_end"] < 0.7 * m["surface_mm_start"], (garment.cls, m)
        assert m["scan_to_garment_mm"] < 25.0


def test_each_garment_error_falls_well_below_its_start(fitted):
    _assert_both_garments_fitted(fitted)


def test_garment_networks_in_bfloat16_fit_as_well(scan_folder, monkeypatch):
    """Where the CPU has bfloat16 in hardware the garment networks run under its autocast (precision.py),
    here forced on any CPU: the body stays float32 in both garment stages (with the body still and free), and
    the fit is as good."""
    monkeypatch.setattr(precision, "bf16_helps", lambda: True)
    _assert_both_garments_fitted(fit_scan(str(scan_folder / "scan.ply"), recipe=TINY, seed=0))


def test_outfit_folder_validates_and_reloads(fitted, scan_folder, tmp_path):
    folder = tmp_path / "outfit"
    folder.mkdir()
    scan = read_scan(str(scan_folder / "scan.ply"))
    fitted.save(str(folder), preview_scan=(scan.points, scan.faces, fitted.labels))
    assert validate_folder(str(folder)) == []
    again = Outfit.load(str(folder))
    assert [g.cls for g in again.garments] == [g.cls for g in fitted.garments]
    assert np.allclose(again.body_vertices, fitted.body_vertices, atol=1e-5)
    assert np.allclose(again.shape, fitted.shape) and np.allclose(again.pose, fitted.pose)
    assert np.allclose(again.translation, fitted.translation) and np.array_equal(again.labels, fitted.labels)
    assert again.body_colours is None and all(g.colours is None for g in again.garments)  # a scan without colours
    for a, b in zip(again.garments, fitted.garments):
        assert np.allclose(a.z, b.z) and np.array_equal(a.faces, b.faces) and a.metrics == b.metrics
        assert np.allclose(a.vertices, b.vertices, atol=1e-5)
        assert np.allclose(a.canonical_vertices, b.canonical_vertices, atol=1e-5)
    record = json.loads((folder / "outfit.json").read_text())
    assert len(record["garments"][0]["z_cut"]) == 6 and len(record["garments"][0]["z_style"]) == 12
    # A labelled scan: the segment, hair and relabel stages leave it as it is and report nothing.
    assert [s["name"] for s in record["stages"]] == ["placement", "body", "choose", "garments", "refine", "extract",
                                                     "layering"]
    # The record holds the whole recipe: the fit can be run again from it.
    assert load_recipe(str(folder / "outfit.json")) == load_recipe(TINY)
    assert load_recipe(str(folder)).record() == record["recipe"]
    (folder / "upper.ply").unlink()
    assert any("upper.ply" in p for p in validate_folder(str(folder)))


def test_canonical_garments_pose_to_the_written_ones(fitted, anny_body):
    """The written garments are what their canonical meshes give when posed again (`pose_mesh`, seams
    blended), so that an edited or re-posed outfit starts from the same meshes (layering moves both:
    test_layering checks its maps)."""
    shape = torch.as_tensor([fitted.shape], dtype=anny_body.dtype)
    pose = torch.as_tensor([fitted.pose], dtype=anny_body.dtype)
    translation = torch.as_tensor([fitted.translation], dtype=anny_body.dtype)
    to_scan = np.asarray(fitted.to_scan)
    for garment in fitted.garments:
        model = load_garment_model(garment.cls)
        mesh = GarmentMesh(garment.cls, garment.canonical_vertices, garment.canonical_faces)
        posed = pose_mesh(model, anny_body, mesh, shape, pose, translation).vertices
        posed = posed @ to_scan[:3, :3].T + to_scan[:3, 3]
        error = np.linalg.norm(posed - garment.vertices, axis=1)
        assert np.median(error) < 1e-5 and np.mean(error < 1e-3) > 0.99, garment.cls


def test_same_seed_same_outfit(scan_folder, fitted):
    """Same seed, same numbers to the last bit (a one-rounding difference grows to 1e-3 in a code within a
    stage, so only exact equality tells reproducible from not); another seed gives another fit."""
    again = fit_scan(str(scan_folder / "scan.ply"), recipe=TINY, seed=0)
    other = fit_scan(str(scan_folder / "scan.ply"), recipe=TINY, seed=1)
    assert np.array_equal(again.shape, fitted.shape) and np.array_equal(again.pose, fitted.pose)
    assert np.array_equal(again.translation, fitted.translation)
    assert np.array_equal(again.body_vertices, fitted.body_vertices) and np.array_equal(again.labels, fitted.labels)
    assert [g.cls for g in again.garments] == [g.cls for g in fitted.garments]
    for a, b in zip(again.garments, fitted.garments):
        assert np.array_equal(a.z, b.z)
        assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    assert np.abs(np.asarray(other.pose) - np.asarray(fitted.pose)).max() > 1e-3
    assert not np.array_equal(other.garments[0].z, fitted.garments[0].z)
    assert not torch.are_deterministic_algorithms_enabled()  # the caller's setting is back


def _with_segment_stages(count: int):
    """The tiny recipe with `count` segment stages after its body stage."""
    recipe = load_recipe(TINY)
    segment = next(s for s in recipe.stages if s.kind == "segment")
    others = [s for s in recipe.stages if s.kind != "segment"]
    recipe.stages = others[:2] + [segment] * count + others[2:]
    return recipe


@pytest.mark.parametrize("segment_stages", [1, 2])
def test_unlabelled_scan_is_segmented(scan_folder, segment_stages):
    """The segment stage labels an unlabelled scan; a second one replaces the first's labels and notes."""
    scan = read_scan(str(scan_folder / "scan.ply"))
    truth = scan.labels.copy()
    recipe = _with_segment_stages(segment_stages)
    outfit = fit_scan(scan=dataclasses.replace(scan, labels=None), recipe=recipe, seed=0)
    assert outfit.labels is not None and len(outfit.labels) == len(truth)
    assert np.mean(outfit.labels == truth) > 0.7
    assert sum("segmented" in note for note in outfit.info["notes"]) == 1
    assert not any("lowered under" in note for note in outfit.info["notes"])  # its own labels are not trusted for that
    assert [s["kind"] for s in outfit.info["stages"]].count("segment") == segment_stages


def test_an_unlabelled_scan_and_a_recipe_that_never_segments_it_is_a_clear_error(scan_folder):
    scan = dataclasses.replace(read_scan(str(scan_folder / "scan.ply")), labels=None)
    recipe = _with_segment_stages(0)
    recipe.stages = [s for s in recipe.stages if s.kind != "hair"]
    with pytest.raises(InputError, match="no labels and the recipe segments it in no stage before 'choose'"):
        fit_scan(scan=scan, recipe=recipe, seed=0)


def test_awkward_scans_still_fit(scan_folder, tmp_path):
    """Millimetres, z up, a point cloud without faces, with a class of too few points: an outfit and notes."""
    scan = read_scan(str(scan_folder / "scan.ply"))
    labels = scan.labels.copy()
    labels[np.nonzero(labels == 0)[0][:50]] = 5  # 50 'hair' points: too few to fit
    z_up = scan.points[:, [0, 2, 1]] * np.array([1.0, -1.0, 1.0]) * 1000.0
    path = tmp_path / "cloud_mm_zup.ply"
    write_scan_ply(path, z_up, None, labels=labels)
    body_only = load_recipe(TINY)
    outfit = fit_scan(str(path), recipe=body_only, seed=0)
    notes = " ".join(outfit.info["notes"])
    assert "millimetres" in notes and "+z" in notes and "hair: only" in notes and "not fitted" in notes
    assert outfit.body_vertices[:, 2].max() - outfit.body_vertices[:, 2].min() > 1200  # in the file's mm, z up
    assert {g.cls for g in outfit.garments} <= {"upper", "pants"}


def test_cli_fit_stopped_by_sigterm_removes_its_hidden_folder(scan_folder, tmp_path):
    """`timeout` and job schedulers stop a run with SIGTERM: the staged folder goes, as on Ctrl-C."""
    runs = tmp_path / "runs"
    process = subprocess.Popen([sys.executable, "-m", "smplicit_fit.cli.main", str(scan_folder / "scan.ply"),
                                "--out", str(runs / "outfit"), "--recipe", TINY, "--quiet"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while not list(runs.glob(".outfit.partial-*")):
        assert process.poll() is None, process.communicate()[1]
        assert time.monotonic() < deadline, "the fit never staged its output"
        time.sleep(0.02)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 143, stderr
    assert "terminated; nothing was written" in stderr and "Traceback" not in stderr
    assert list(runs.iterdir()) == []


def test_cli_fit_writes_an_outfit(scan_folder, tmp_path):
    out = tmp_path / "outfit"
    result = subprocess.run([sys.executable, "-m", "smplicit_fit.cli.main", str(scan_folder / "scan.ply"),
                             "--out", str(out), "--recipe", TINY, "--quiet"],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert validate_folder(str(out)) == []
    assert "preview.png" in result.stdout
    for name in ("body.ply", "upper.ply", "pants.ply", "avatar.glb", "canonical/upper.ply", "labels.npy"):
        assert (out / name).exists(), name


def test_the_fits_avatar_passes_the_gltf_validator(fitted, tmp_path):
    fitted.save(str(tmp_path))
    assert validator_problems(tmp_path / "avatar.glb") == []


def _bare_chest(scan):
    """Points and normals of the bare chest that an open jacket shows: skin of the scan facing forward, within
    4 cm of the body's midline, between 5 cm above the jacket's hem and 15 cm below its top."""
    mesh = trimesh.Trimesh(scan.vertices, scan.faces, process=False)
    jacket = np.concatenate([g.vertices for g in scan.garments if g.cls == "upper"])
    y = scan.vertices[:, 1]
    chest = ((scan.labels == LABELS["skin"]) & (mesh.vertex_normals[:, 2] > 0.7)
             & (np.abs(scan.vertices[:, 0] - np.median(scan.body_vertices[:, 0])) < 0.04)
             & (y > jacket[:, 1].min() + 0.05) & (y < jacket[:, 1].max() - 0.15))
    return scan.vertices[chest], mesh.vertex_normals[chest]


def test_an_open_jacket_is_fitted_open(anny_body, tmp_path):
    """An open jacket over a bare chest is fitted open: few rays out of the chest between its fronts meet the
    fitted garment within 8 cm (the false-cloth term: 1 %; without it, all of them)."""
    scan = scans.make_scan(anny_body, np.random.default_rng(52), OPTIONS)
    assert [g["type"] for g in scan.outfit if g["class"] == "upper"] == ["jacket"]
    points, normals = _bare_chest(scan)
    assert len(points) > 50
    write_scan_folder(tmp_path / "scan_000", scan, anny_body.name, seed=[52])
    fitted = fit_scan(str(tmp_path / "scan_000" / "scan.ply"), recipe=TINY, seed=0)
    upper = next(g for g in fitted.garments if g.cls == "upper")
    rays = trimesh.Trimesh(upper.vertices, upper.faces, process=False).ray
    hits, ray_index, _ = rays.intersects_location(points + 0.005 * normals, normals, multiple_hits=False)
    near = np.linalg.norm(hits - points[ray_index], axis=1) < 0.08
    covered = len(np.unique(ray_index[near])) / len(points)
    assert covered < 0.15, covered


def test_a_coloured_scan_colours_the_body_and_garments(scan_folder, tmp_path):
    """Each fitted mesh takes the colour of the nearest scan point of its own label: the body the skin's (even
    where clothes hid it), each garment its class's; the colours are written and read back."""
    scan = read_scan(str(scan_folder / "scan.ply"))
    palette = {LABELS["skin"]: (230, 180, 150), LABELS["upper"]: (20, 60, 200), LABELS["pants"]: (40, 40, 40)}
    colours = np.array([palette[label] for label in scan.labels], np.uint8)
    outfit = fit_scan(scan=dataclasses.replace(scan, colors=colours), recipe=TINY, seed=0)
    assert np.all(outfit.body_colours == palette[LABELS["skin"]])  # the scan's own labels choose the points
    for garment in outfit.garments:
        assert np.all(garment.colours == palette[LABELS[garment.cls]]), garment.cls
    folder = tmp_path / "outfit"
    folder.mkdir()
    outfit.save(str(folder))
    again = Outfit.load(str(folder))
    assert np.array_equal(again.body_colours, outfit.body_colours)
    assert all(np.array_equal(a.colours, b.colours) for a, b in zip(again.garments, outfit.garments))
