"""repose and edit: the library calls and the commands, their round trips and their refusals."""
import hashlib
import json
import os

import numpy as np
import pytest
import torch

from smplicit_fit.body.poses import save_pose
from smplicit_fit.cli.main import main
from smplicit_fit.editing.edit import Edits, extract_again, parse_edits, stature
from smplicit_fit.editing.repose import inside_share
from smplicit_fit.errors import InputError
from smplicit_fit.outfit import Outfit

from .mesh_checks import validator_problems
from .outfit_fixture import make_outfit


@pytest.fixture(scope="module")
def outfit(anny_body):
    return make_outfit(anny_body)


@pytest.fixture(scope="module")
def outfit_folder(outfit, tmp_path_factory):
    folder = tmp_path_factory.mktemp("edit") / "outfit"
    folder.mkdir()
    outfit.save(str(folder))
    return folder


def _largest_gap(a: Outfit, b: Outfit) -> float:
    """Largest vertex distance (scan units) between two outfits' meshes, garments matched by class."""
    assert [g.cls for g in a.garments] == [g.cls for g in b.garments]
    gaps = [np.abs(a.body_vertices - b.body_vertices).max()]
    gaps += [np.abs(x.vertices - y.vertices).max() for x, y in zip(a.garments, b.garments)]
    return float(max(gaps))


def test_repose_to_the_fitted_pose_gives_the_outfit_back(outfit, anny_body, tmp_path):
    again = outfit.repose(torch.as_tensor([outfit.pose]), anny_body)
    assert _largest_gap(again, outfit) < 1e-4  # 0.1 mm
    save_pose(tmp_path / "fitted.json", torch.as_tensor([outfit.pose]))
    from_file = outfit.repose(str(tmp_path / "fitted.json"), anny_body)
    assert _largest_gap(from_file, outfit) < 1e-4
    assert from_file.info["history"][-1]["repose"] == str(tmp_path / "fitted.json")


@pytest.mark.parametrize("pose", ["t-pose", "walk"])
def test_reposed_garments_stay_outside_the_body(outfit, anny_body, pose):
    reposed = outfit.repose(pose, anny_body)
    assert _largest_gap(reposed, outfit) > 0.05  # it did move
    shares = inside_share(reposed, depth=0.003)
    assert max(shares.values()) <= 0.02, shares
    assert reposed.garments[0].canonical_vertices is outfit.garments[0].canonical_vertices


def test_an_edit_without_changes_keeps_the_meshes(outfit, anny_body):
    same = outfit.edit(Edits(), anny_body)
    assert _largest_gap(same, outfit) == 0.0
    assert same.info["history"][-1]["edit"] == {}


def test_an_edit_that_sets_a_value_as_it_is_changes_nothing(outfit, anny_body):
    upper = outfit.garment("upper")
    again = outfit.edit(parse_edits(z=[f"upper.cut[0]={upper.z[0]!r}"]), anny_body)
    assert again.garment("upper") is upper


def test_a_garment_extracted_again_is_the_one_fitted(outfit, anny_body):
    """From its model and code, at the resolution the outfit records, on its body: what an edit extracts."""
    for garment in outfit.garments:
        again = extract_again(outfit, garment, anny_body)
        assert np.array_equal(again.faces, garment.faces)
        assert np.abs(again.vertices - garment.vertices).max() < 1e-4, garment.cls


def test_prototype_interpolation_remove_and_add(outfit, anny_body):
    hoodie = outfit.edit(prototype={"upper": "hoodie"}, body_model=anny_body)
    assert not np.allclose(hoodie.garment("upper").z, outfit.garment("upper").z)
    assert hoodie.garment("pants") is outfit.garment("pants")  # untouched garments are kept as they are
    halfway = outfit.edit(interpolate={"upper": ("hoodie", 0.5)}, body_model=anny_body)
    middle = (np.asarray(outfit.garment("upper").z) + np.asarray(hoodie.garment("upper").z)) / 2
    assert np.allclose(halfway.garment("upper").z, middle)
    skirted = outfit.edit(remove=["pants"], add={"skirt": "midi"}, body_model=anny_body)
    assert [g.cls for g in skirted.garments] == ["upper", "skirt"]
    assert len(skirted.garment("skirt").faces) > 1000
    assert skirted.info["history"][-1]["edit"] == {"remove": ["pants"], "add": {"skirt": "midi"}}


def test_a_taller_body_takes_its_garments_along(outfit, anny_body):
    taller = outfit.edit(body={"height": 1.80}, body_model=anny_body)  # the keywords of Outfit.edit
    shape = torch.as_tensor([taller.shape])
    assert abs(stature(anny_body, shape) - 1.80) < 0.005
    assert taller.garment("upper").z == outfit.garment("upper").z
    rise = taller.garment("upper").vertices[:, 1].max() - outfit.garment("upper").vertices[:, 1].max()
    grow = taller.body_vertices[:, 1].max() - outfit.body_vertices[:, 1].max()
    assert grow > 0.02 and rise > 0.5 * grow  # the top rose with the shoulders
    assert abs(taller.body_vertices[:, 1].min() - outfit.body_vertices[:, 1].min()) < 1e-4  # on the same floor


@pytest.mark.parametrize("edits, message", [
    (Edits(z={"upper.cut[9]": 1.0}), "index out of range"),
    (Edits(z={"upper.style[-1]": 1.0}), "index out of range"),
    (Edits(z={"coat.cut[0]": 1.0}), "unknown garment 'coat'"),
    (Edits(prototype={"skirt": "midi"}), "this outfit has no skirt"),
    (Edits(prototype={"upper": "poncho"}), "no upper prototype 'poncho'"),
    (Edits(add={"upper": "tank"}), "has an upper already"),
    (Edits(pca={"upper": {99: 1.0}}), "component out of range"),
    (Edits(body={"height": 3.5}), "stature"),
    (Edits(body={"wingspan": 0.5}), "unknown body shape value 'wingspan'"),
])
def test_bad_edits_are_one_line_errors(outfit, anny_body, edits, message):
    with pytest.raises(InputError, match=message) as error:
        outfit.edit(edits, anny_body)
    assert "\n" not in str(error.value)


def _digest(folder) -> str:
    digest = hashlib.sha256()
    for root, _, files in sorted(os.walk(folder)):
        for name in sorted(files):
            with open(os.path.join(root, name), "rb") as handle:
                digest.update(name.encode() + handle.read())
    return digest.hexdigest()


def _bad_pose(tmp_path, joints):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"format": "smplicit-fit pose", "version": 1, "units": "radians", "joints": joints}))
    return str(path)


@pytest.mark.parametrize("case", ["not an outfit", "unknown joint", "pose with NaN", "unknown garment",
                                  "z out of range", "out is the input"])
def test_cli_refuses_bad_input_with_one_line_and_leaves_the_input(outfit_folder, tmp_path, capsys, case):
    before = _digest(outfit_folder)
    out = str(tmp_path / "out")
    argv = {
        "not an outfit": ["repose", str(tmp_path), "--pose", "walk", "--out", out],
        "unknown joint": ["repose", str(outfit_folder), "--pose", _bad_pose(tmp_path, {"left_elbo": [0, 1, 0]}),
                          "--out", out],
        "pose with NaN": ["repose", str(outfit_folder), "--pose", None, "--out", out],
        "unknown garment": ["edit", str(outfit_folder), "--remove", "cape", "--out", out],
        "z out of range": ["edit", str(outfit_folder), "--z", "upper.cut[6]=0.5", "--out", out],
        "out is the input": ["edit", str(outfit_folder), "--remove", "pants", "--out", str(outfit_folder),
                             "--force"],
    }[case]
    if case == "pose with NaN":
        path = tmp_path / "nan.json"
        path.write_text('{"format": "smplicit-fit pose", "version": 1, "units": "radians", '
                        '"joints": {"left_elbow": [0, NaN, 0]}}')
        argv[3] = str(path)
    capsys.readouterr()
    assert main(argv) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"smplicit-fit {argv[0]}: error:") and "\n" not in err and "Traceback" not in err
    expected = {"not an outfit": "outfit.json is missing", "unknown joint": "left_elbo", "pose with NaN": "non-finite",
                "unknown garment": "unknown garment 'cape'", "z out of range": "index out of range",
                "out is the input": "--out is the input"}[case]
    assert expected in err, err
    assert _digest(outfit_folder) == before
    assert not os.path.exists(out) or case == "out is the input"


@pytest.mark.slow
def test_cli_repose_and_edit_write_outfits(outfit_folder, tmp_path):
    assert main(["repose", str(outfit_folder), "--pose", "t-pose", "--out", str(tmp_path / "t"), "--quiet"]) == 0
    reposed = Outfit.load(str(tmp_path / "t"))
    assert reposed.info["history"][-1]["repose"] == "t-pose"
    assert main(["edit", str(tmp_path / "t"), "--prototype", "upper=tank", "--out", str(tmp_path / "e"),
                 "--quiet"]) == 0
    edited = Outfit.load(str(tmp_path / "e"))
    assert [list(step)[0] for step in edited.info["history"]] == ["repose", "edit"]
    for name in ("avatar.glb", "viewer.html", "turntable.gif", "preview.png"):
        assert os.path.getsize(tmp_path / "e" / name) > 1000
    for folder in ("t", "e"):
        assert validator_problems(tmp_path / folder / "avatar.glb") == [], folder


def test_a_garment_made_again_is_kept_under_the_one_worn_over_it(outfit, anny_body):
    """Trousers made again come out of their model whole: where the T-shirt covers them they are lowered under
    it, as the fit would have (after that, nothing is left to lower); a T-shirt made again is not lowered."""
    from smplicit_fit.editing import layering
    from smplicit_fit.geometry.transforms import apply_transform

    edited = outfit.edit(prototype={"pants": "shorts"}, body_model=anny_body)
    lowered = edited.info["history"][-1]["lowered_share"]
    assert lowered["pants"] > 0.01 and lowered["upper"] == 0.0
    to_canonical = np.linalg.inv(edited.to_scan)
    meshes = {g.cls: (apply_transform(to_canonical, g.vertices), g.faces) for g in edited.garments}
    body = apply_transform(to_canonical, edited.body_vertices)
    assert ("pants", "upper") in layering.worn_over(meshes, body, edited.body_faces)
    again = np.linalg.norm(layering.keep_under(meshes, body, edited.body_faces, {("pants", "upper")})["pants"], axis=1)
    assert np.mean(again > 0.0005) < 0.01 and again.max() < 0.003, (np.mean(again > 0.0005), again.max())


def test_an_edit_of_a_reposed_outfit_keeps_the_cloth_outside_the_body(outfit, anny_body):
    """A garment made again is posed into the outfit's present pose by skinning; in a seated pose that passes
    cloth into the bent hips unless it is brought out, as repose does."""
    seated = outfit.repose("sit", anny_body)
    edited = seated.edit(prototype={"pants": "shorts"}, body_model=anny_body)
    assert edited.info["history"][-1]["pushed_out_share"]["pants"] > 0
    assert inside_share(edited, depth=0.003)["pants"] <= 0.02


@pytest.mark.parametrize("edits, message", [
    (Edits(remove=["upper"], prototype={"upper": "hoodie"}), "choose one"),
])
def test_removing_and_changing_one_garment_is_refused(outfit, anny_body, edits, message):
    with pytest.raises(InputError, match=message):
        outfit.edit(edits, anny_body)


def test_a_code_of_another_length_than_the_models_is_a_clear_error(outfit, anny_body):
    import dataclasses

    short = dataclasses.replace(outfit, garments=[dataclasses.replace(outfit.garment("upper"), z=[0.1] * 5)])
    with pytest.raises(InputError, match="pass them with --models"):
        short.edit(body={"weight": 0.7}, body_model=anny_body)


def test_a_pose_file_may_be_a_path(outfit, anny_body, tmp_path):
    save_pose(tmp_path / "fitted.json", torch.as_tensor([outfit.pose]))
    assert _largest_gap(outfit.repose(tmp_path / "fitted.json", anny_body), outfit) < 1e-4


def test_a_negative_seed_is_refused_before_any_work(outfit_folder, tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        main(["edit", str(outfit_folder), "--add", "skirt=random", "--seed", "-1", "--out", str(tmp_path / "x")])
    assert stop.value.code == 2 and "seeds are 0 or more" in capsys.readouterr().err
