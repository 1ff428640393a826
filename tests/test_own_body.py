"""A body other than Anny end to end on the command line: wardrobe data made on it, a garment model trained
for it, and a fit that needs that model (the path an SMPL licence holder takes; tests/smpl_fixture.py)."""
import os

import numpy as np
import pytest
import trimesh

from smplicit_fit.body import load_body_model
from smplicit_fit.cli.main import main
from smplicit_fit.errors import InputError
from smplicit_fit.fitting.fit import fit_scan
from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments.model import model_for, read_garment_models, shipped_model_path
from smplicit_fit.wardrobe import dataset

from .smpl_fixture import synthetic_smpl_arrays

TINY_TRAINING = """
cls = "shoes"
[data]
garments = 2
seed = 3
per_body = 2
points = 2000
[train]
iterations = 3
batch_garments = 2
points_per_garment = 256
bf16 = false
threads = 1
"""


@pytest.fixture(scope="module")
def own_body(tmp_path_factory):
    """The synthetic SMPL file and two pairs of shoes made on it (its 24 balls are too coarse for the classes
    that encode against 500 body vertices)."""
    folder = tmp_path_factory.mktemp("own_body")
    np.savez(folder / "model.npz", **synthetic_smpl_arrays(vertices_per_joint=42))
    spec = f"smpl:{folder / 'model.npz'}"
    dataset.generate_garments(str(folder / "data"), 2, ["shoes"], seed=3, jobs=1, garments_per_body=2, n_points=2000,
                              body_spec=spec)
    (folder / "tiny.toml").write_text(TINY_TRAINING)
    return folder, spec


def test_a_model_trained_for_another_body_is_the_one_a_fit_on_it_takes(own_body, anny_body, tmp_path, capsys):
    folder, spec = own_body
    data, recipe = str(folder / "data"), str(folder / "tiny.toml")
    assert main(["train", "shoes", "--body", spec, "--data", data, "--config", recipe, "--out", str(tmp_path / "run"),
                 "--quiet"]) == 0
    models = read_garment_models([str(tmp_path / "run")])
    body = load_body_model(spec)
    assert list(models) == ["shoes"] and models["shoes"].body_model == body.name
    assert model_for("shoes", body, models) is models["shoes"]
    assert models["shoes"].config["recipe"]["body"] == body.name
    with pytest.raises(InputError, match="--models"):
        model_for("pants", body, models)  # the shipped pants model is Anny's
    with pytest.raises(InputError, match="'smpl:"):
        model_for("shoes", anny_body, models)

    # Data made on the other body does not train a model for Anny.
    capsys.readouterr()
    assert main(["train", "shoes", "--data", data, "--config", recipe, "--out", str(tmp_path / "anny-run"),
                 "--quiet"]) == 1
    assert "made on the 'smpl:" in capsys.readouterr().err
    assert not (tmp_path / "anny-run" / "shoes.pt").exists()

    # A fit on the other body with the shipped models stops before fitting, and says what to do.
    scan = tmp_path / "person.ply"
    trimesh.Trimesh(anny_body.canonical(anny_body.default_shape())[0].numpy(), anny_body.faces,
                    process=False).export(scan)
    assert main([str(scan), "--out", str(tmp_path / "fit"), "--body", spec, "--quiet"]) == 1
    error = capsys.readouterr().err.strip()
    assert len(error.splitlines()) == 1 and "--models" in error and "train" in error
    assert not (tmp_path / "fit").exists()
    stages = []
    with pytest.raises(InputError, match="--models"):
        fit_scan(str(scan), body_spec=spec, progress=lambda *step: stages.append(step))
    assert stages == []  # refused before the first body stage


def test_garment_model_paths_are_checked(tmp_path):
    (tmp_path / "empty").mkdir()
    (tmp_path / "notes.pt").write_bytes(b"not a model")
    for path, message in ((tmp_path / "missing", "not found"), (tmp_path / "empty", "holds no garment model"),
                          (tmp_path / "notes.pt", "cannot read")):
        with pytest.raises(InputError, match=message):
            read_garment_models([str(path)])
    pants = shipped_model_path("pants")
    assert list(read_garment_models([pants])) == ["pants"]
    assert sorted(read_garment_models([os.path.dirname(pants)])) == sorted(CLASSES)
    with pytest.raises(InputError, match="two pants models"):
        read_garment_models([pants, os.path.dirname(pants)])
