import json
import os

import numpy as np
import pytest
import trimesh
from PIL import Image

from smplicit_fit.bench import metrics
from smplicit_fit.bench.baselines import fit_offsets
from smplicit_fit.bench.report import COLUMNS, table
from smplicit_fit.bench.sizer import list_sizer_scans, read_sizer_scan
from smplicit_fit.errors import InputError


def test_concentric_spheres_give_their_radius_difference():
    inner = trimesh.creation.icosphere(subdivisions=5, radius=0.30)
    outer = trimesh.creation.icosphere(subdivisions=5, radius=0.32)
    points = trimesh.sample.sample_surface(outer, 5000, seed=0)[0]
    d = metrics.points_to_surface(points, inner.vertices, inner.faces)
    assert metrics.mean_mm(d) == pytest.approx(20.0, abs=0.2)
    back = metrics.surface_to_points(inner.vertices, inner.faces, outer.vertices, samples=5000)
    assert metrics.mean_mm(back) == pytest.approx(20.0, abs=1.5)
    assert metrics.vertex_error_mm(inner.vertices * 1.1, inner.vertices) == pytest.approx(30.0, abs=0.1)


def test_offsets_baseline_grows_a_sphere_onto_a_bigger_one():
    inner = trimesh.creation.icosphere(subdivisions=3, radius=0.30)
    outer = trimesh.creation.icosphere(subdivisions=4, radius=0.33)
    grown = fit_offsets(np.asarray(inner.vertices), np.asarray(inner.faces), np.asarray(outer.vertices), iterations=150)
    radius = np.linalg.norm(grown, axis=1)
    assert abs(np.median(radius) - 0.33) < 0.004


def _sizer_folder(root):
    """A tiny scan in the SIZER layout: textured OBJ, JPG texture, UV segmentation PNG, registration npz."""
    folder = root / "subject01" / "shirt_pants"
    folder.mkdir(parents=True)
    mesh = trimesh.creation.cylinder(radius=0.2, height=1.7, sections=24).subdivide_to_size(0.05)
    mesh.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    mesh.apply_translation([0, 0.85, 0])
    y = mesh.vertices[:, 1]
    uv = np.stack([np.full(len(y), 0.5), (y - y.min()) / np.ptp(y)], 1)  # v follows height
    mesh.visual = trimesh.visual.TextureVisuals(uv=uv, image=Image.new("RGB", (8, 8), (128, 128, 128)))
    mesh.export(folder / "model_0.8.obj")
    Image.new("RGB", (16, 16), (200, 180, 160)).save(folder / "model_0.8.jpg")
    seg = np.zeros((100, 100, 3), np.uint8)  # rows from the top (v = 1): other, upper, lower, floor
    seg[:20] = (0, 0, 255)
    seg[20:55] = (255, 0, 0)
    seg[55:95] = (0, 255, 0)
    seg[95:] = (0, 0, 0)
    Image.fromarray(seg).save(folder / "model_0.8_seg.png")
    np.savez(folder / "singlemesh_0.npz", betas=np.zeros(10), pose=np.zeros(72), trans=np.zeros(3))
    return root, y


def test_sizer_layout_reader(tmp_path):
    root, heights = _sizer_folder(tmp_path / "sizer")
    folders = list_sizer_scans(str(root))
    assert len(folders) == 1
    scan = read_sizer_scan(folders[0])
    assert set(np.unique(scan.labels)) == {0, 1, 2}
    top = scan.vertices[:, 1] > np.quantile(scan.vertices[:, 1], 0.9)
    assert np.all(scan.labels[top] == 0)  # "other" at the top: fitted as skin
    middle = np.abs(scan.vertices[:, 1] - 1.1) < 0.05
    assert np.all(scan.labels[middle] == 1)
    assert len(scan.vertices) < len(heights)  # floor/noise dropped
    assert scan.faces.max() < len(scan.vertices)
    assert scan.registration["betas"].shape == (10,)


def test_sizer_reader_errors(tmp_path):
    with pytest.raises(InputError):
        list_sizer_scans(str(tmp_path / "nothing"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError):
        list_sizer_scans(str(tmp_path / "empty"))


def test_report_table_layout():
    def method_scores(value):
        return {"classes": {"upper": {"to_surface_mm": value, "to_scan_mm": value},
                            "pants": {"to_surface_mm": 2 * value, "to_scan_mm": 1}},
                "seconds": 10, "body_error_mm": 12.0}

    scans = [{"name": f"s{k}", "sleeves": sleeve, "methods": {m: method_scores(k + 1.0) for m in
              ("body only", "body + offsets", "smplicit-fit", "smplicit-fit unlabelled", "smplicit-fit fast")}}
             for k, sleeve in enumerate(("short", "long"))]
    summary = table(scans)
    row = summary["smplicit-fit"]["table2"]
    assert set(row) == set(COLUMNS)
    assert row["short upper"] == 1.0 and row["long lower"] == 4.0


@pytest.mark.slow
def test_two_scan_bench_writes_a_well_formed_report(tmp_path):
    from smplicit_fit.bench.run import make_data, run_bench
    from smplicit_fit.wardrobe.scans import ScanOptions

    tiny = os.path.join(os.path.dirname(__file__), "data", "tiny.toml")
    small = ScanOptions(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=10000, holes=1, noise=0.001,
                        shoes_probability=0.0, hair_probability=0.0, two_layers_probability=0.0)
    folders = make_data(str(tmp_path / "data"), 2, seed=5, jobs=1, options=small)
    report = run_bench(str(tmp_path), folders, "project", jobs=1, recipes=(tiny, tiny))
    for name in ("report.md", "report.json", "table2.png", "contact_sheet.png"):
        assert (tmp_path / name).exists(), name
    data = json.loads((tmp_path / "report.json").read_text())
    assert len(data["scans"]) == 2
    assert set(data["summary"]) == {"body only", "body + offsets", "smplicit-fit", "smplicit-fit unlabelled",
                                    "smplicit-fit fast"}
    assert all(0 <= s["methods"]["smplicit-fit unlabelled"]["label_accuracy"] <= 1 for s in data["scans"])
    text = (tmp_path / "report.md").read_text()
    assert "| smplicit-fit |" in text and "paper, real SIZER scans" in text
    upper = [s["methods"]["smplicit-fit"]["classes"]["upper"]["to_surface_mm"] for s in data["scans"]]
    body_only = [s["methods"]["body only"]["classes"]["upper"]["to_surface_mm"] for s in data["scans"]]
    assert all(u < b for u, b in zip(upper, body_only))  # garments explain their points better than the naked body
    assert report["summary"]["smplicit-fit"]["body_error_mm"] < 60
    assert {"cpu_model", "bf16_hardware", "cpu_count"} <= set(data["machine"])  # times mean little without them


@pytest.mark.parametrize("name, expected", [
    ("AMD EPYC", "AMD EPYC (family 25, model 17)"),  # two EPYCs of 2x different speed both say only this
    ("Intel(R) Xeon(R) Processor @ 2.00GHz", "Intel(R) Xeon(R) Processor @ 2.00GHz"),
])
def test_cpu_model_adds_family_and_model_only_to_a_generic_name(tmp_path, name, expected):
    from smplicit_fit.bench.machine import cpu_model

    block = (f"processor\t: 0\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: {name}\n\n"
             "processor\t: 1\nmodel name\t: other\n")
    (tmp_path / "cpuinfo").write_text(block)
    assert cpu_model(str(tmp_path / "cpuinfo")) == expected


def test_training_bench_keeps_only_earlier_classes_timed_here_with_the_recipe_as_it_stands(tmp_path, monkeypatch):
    """Re-timing one recipe keeps the others' rows, but never rows from another machine or an older recipe:
    the total must add up times that belong together."""
    import importlib.util

    from smplicit_fit.config import load_toml
    from smplicit_fit.garments.training import TrainingRecipe
    from smplicit_fit.resources import recipe_path

    spec = importlib.util.spec_from_file_location(
        "bench_train", os.path.join(os.path.dirname(__file__), "..", "bench", "bench_train.py"))
    bench_train = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench_train)

    def row(cls, **changed):
        recipe = load_toml(recipe_path(f"train-{cls}.toml"), TrainingRecipe)
        return {**bench_train.recipe_fields(recipe), "hours_recipe": 1.0, "hours_float32": 1.0, **changed}

    earlier = {"machine": bench_train.machine(),
               "classes": {"pants": row("pants"), "skirt": row("skirt", points_per_garment=1)}}
    path = tmp_path / "train.json"
    path.write_text(json.dumps(earlier))
    monkeypatch.setattr(bench_train, "RESULT_PATH", str(path))
    assert bench_train.earlier_classes() == {"pants": row("pants")}
    earlier["machine"]["cpu_count"] += 1
    path.write_text(json.dumps(earlier))
    assert bench_train.earlier_classes() == {}
