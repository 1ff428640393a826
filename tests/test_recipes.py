import os
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from smplicit_fit.errors import InputError
from smplicit_fit.fitting.recipe import (
    ChooseStage,
    ExtractStage,
    GarmentStage,
    HairStage,
    LayeringStage,
    Recipe,
    SegmentStage,
    load_recipe,
    validate,
)
from smplicit_fit.resources import recipe_path


@pytest.mark.parametrize("name", ["scan", "scan-fast"])
def test_shipped_recipes_load(name):
    recipe = load_recipe(name)
    kinds = [s.kind for s in recipe.stages]
    assert kinds[0] == "placement" and "body" in kinds and "garments" in kinds
    assert kinds.index("choose") < kinds.index("garments") < kinds.index("extract") < kinds.index("layering")


def test_fast_recipe_does_about_half_the_work():
    def work(recipe):
        return sum(s.iterations * s.points for s in recipe.stages if s.kind in ("body", "garments"))

    assert 0.3 < work(load_recipe("scan-fast")) / work(load_recipe("scan")) < 0.6


def _edited(tmp_path, old, new):
    text = open(recipe_path("scan.toml")).read()
    assert old in text
    path = tmp_path / "my.toml"
    path.write_text(text.replace(old, new, 1))
    return str(path)


@pytest.mark.parametrize(
    "old,new,named",
    [
        ("max_points = 60000", "max_pionts = 60000", "max_pionts"),
        ("max_points = 60000", 'max_points = "many"', "max_points"),
        ("iterations = 40", "iterations = 6.5", "stages[1].iterations"),
        ('kind = "body"', 'kind = "bodyy"', "kind"),
        ('free = ["orientation", "translation", "shape"]', 'free = ["orientation", "height"]', "height"),
        ("skin = 1.0, inside = 2.0", "skn = 1.0, inside = 2.0", "skn"),
        ('schedule = "cosine"', 'schedule = "sometimes"', "schedule"),
        ("warmup = 10", "warmup = -1", "warmup"),
        # A field that the stage's kind does not have is as wrong as an unknown one.
        ('kind = "garments"\nfree = ["z"]', 'kind = "garments"\nhypotheses = 2\nfree = ["z"]', "stages[9].hypotheses"),
        ('kind = "extract"\nresolution = 192', 'kind = "extract"\nresolution = 192\niterations = 3', "iterations"),
        # Stages that need an earlier one.
        ('kind = "choose"\nmin_points = 200', 'kind = "hair"', "needs a choose stage"),
    ],
)
def test_recipe_errors_name_the_key(tmp_path, old, new, named):
    with pytest.raises(InputError) as info:
        load_recipe(_edited(tmp_path, old, new))
    message = str(info.value)
    assert named in message and "\n" not in message


def test_warmup_ramps_the_rate_up_to_the_schedule_s():
    from smplicit_fit.fitting.recipe import BodyStage, learning_rate

    stage = BodyStage("b", iterations=40, lr=0.02, schedule="cosine", warmup=4)
    plain = BodyStage("b", iterations=40, lr=0.02, schedule="cosine")
    assert [learning_rate(stage, k) / learning_rate(plain, k) for k in range(6)] == pytest.approx(
        [0.2, 0.4, 0.6, 0.8, 1.0, 1.0])
    assert learning_rate(plain, 0) == pytest.approx(0.02) and learning_rate(plain, 40) == pytest.approx(0.002)
    short = BodyStage("b", iterations=2, lr=0.02, warmup=4)  # a recipe cut short for a quick try: still ramping
    assert [learning_rate(short, k) for k in range(2)] == pytest.approx([0.004, 0.008])


def test_warmup_keeps_adam_s_first_steps_from_throwing_a_near_fit_off():
    """From next to the minimum of a stiff quadratic in 50 parameters, Adam's full-size first step moves every
    parameter by about lr and the loss jumps; ramped up, the stage never climbs far above where it started."""
    import torch

    from smplicit_fit.fitting.optimise import optimise
    from smplicit_fit.fitting.recipe import BodyStage

    def worst_climb(warmup: int) -> float:
        x = torch.full((50,), 1e-3, requires_grad=True)
        stiffness = torch.linspace(1.0, 100.0, 50)
        losses = []

        def evaluate():
            loss = (stiffness * x.square()).sum()
            losses.append(float(loss.detach()))
            return loss, {}
        optimise(BodyStage("b", iterations=30, lr=0.02, schedule="cosine", warmup=warmup), [{"params": [x]}],
                 evaluate)
        return max(losses) / losses[0]

    assert worst_climb(0) > 50
    assert worst_climb(10) < 20


def test_stages_that_need_an_earlier_one_are_refused_without_it():
    validate(Recipe(stages=[SegmentStage("s"), HairStage("h"), ChooseStage("c"), ExtractStage("e")]), "ok")
    for stages, missing in (([HairStage("h")], "segment"), ([SegmentStage("s"), GarmentStage("g")], "choose"),
                            ([ChooseStage("c"), LayeringStage("l")], "extract")):
        with pytest.raises(InputError, match=f"needs a {missing} stage"):
            validate(Recipe(stages=stages), "r")


def test_recipe_that_is_not_toml(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[[stages]\nname = ")
    with pytest.raises(InputError):
        load_recipe(str(path))


def _run_cli(*args):
    return subprocess.run([sys.executable, "-m", "smplicit_fit.cli.main", *args], capture_output=True, text=True,
                          timeout=300)


def _write_bad_inputs(folder):
    folder.mkdir()
    (folder / "empty.ply").write_bytes(b"")
    (folder / "garbage.ply").write_bytes(os.urandom(500))
    cube = trimesh.creation.box(extents=(0.05, 0.05, 0.05)).subdivide().subdivide().subdivide()
    cube.export(folder / "small.ply")  # too small for a person in any unit
    few = trimesh.PointCloud(np.random.default_rng(0).random((10, 3)))
    few.export(folder / "few.ply")
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.9)
    vertices = np.array(sphere.vertices)
    vertices[5] = np.nan
    trimesh.Trimesh(vertices, sphere.faces, process=False).export(folder / "nan.ply")
    (folder / "notes.txt").write_text("not a scan")
    return ["empty.ply", "garbage.ply", "small.ply", "few.ply", "nan.ply", "notes.txt", "missing.ply"]


@pytest.mark.slow  # a command-line run for each bad input (test_scans checks them in process)
def test_bad_scans_fail_with_one_line_and_write_nothing(tmp_path):
    names = _write_bad_inputs(tmp_path / "in")
    for name in names:
        out = tmp_path / f"out-{name}"
        result = _run_cli(str(tmp_path / "in" / name), "--out", str(out))
        assert result.returncode != 0, name
        lines = [line for line in result.stderr.strip().splitlines() if line.strip()]
        assert len(lines) == 1 and "Traceback" not in result.stderr, (name, result.stderr)
        assert not out.exists(), name
        assert not any(p.name.startswith(f".out-{name}") for p in tmp_path.iterdir()), name


def test_existing_output_is_refused_without_force(tmp_path):
    out = tmp_path / "outfit"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    sphere = tmp_path / "s.ply"
    trimesh.creation.icosphere(subdivisions=3, radius=0.5).export(sphere)
    result = _run_cli(str(sphere), "--out", str(out))
    assert result.returncode != 0 and "--force" in result.stderr
    assert (out / "keep.txt").read_text() == "mine"


def test_help_lists_every_command():
    result = _run_cli("--help")
    listed = {line.split()[0] for line in result.stdout.splitlines() if line.startswith("    ") and line.split()}
    assert {"fit", "photos", "bench", "sample", "edit", "repose", "train", "wardrobe", "body"} <= listed


def test_only_the_command_run_is_imported():
    """Listing the commands loads none of their stacks (torch and open3d took 6-10 s before any command ran);
    a command's own arguments are still there."""
    script = ("import sys; from smplicit_fit.cli.main import main\n"
              "try:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
              "print(sorted(m for m in ('torch', 'open3d', 'smplicit_fit.cli.fit_cmd', 'smplicit_fit.cli.sample_cmd')\n"
              "             if m in sys.modules))")
    listing = subprocess.run([sys.executable, "-c", script, "--help"], capture_output=True, text=True, timeout=300)
    assert listing.returncode == 0 and listing.stdout.strip().endswith("[]")
    sample = subprocess.run([sys.executable, "-c", script, "sample", "--help"], capture_output=True, text=True,
                            timeout=300)
    assert "--prototype" in sample.stdout
    loaded = sample.stdout.strip().splitlines()[-1]
    assert "smplicit_fit.cli.sample_cmd" in loaded and "smplicit_fit.cli.fit_cmd" not in loaded


@pytest.mark.parametrize("photos, scan", [("photos", "scan"), ("photos-fast", "scan-fast")])
def test_photo_recipes_are_the_scan_recipes_with_silhouettes(photos, scan):
    """The photos recipes run the scan recipes' stages, with the silhouette terms in every body stage and no
    colour rule in the segmentation (textured clothes pass for skin)."""
    from smplicit_fit.fitting.recipe import BodyStage, SegmentStage

    with_photos, without = load_recipe(photos), load_recipe(scan)
    assert [(s.name, s.kind) for s in with_photos.stages] == [(s.name, s.kind) for s in without.stages]
    for stage in with_photos.stages:
        if isinstance(stage, BodyStage):
            assert stage.weights["silhouette"] > 0 and stage.weights["silhouette_coverage"] > 0
        if isinstance(stage, SegmentStage):
            assert stage.colours is False
    assert all(getattr(s, "colours", True) for s in without.stages)
