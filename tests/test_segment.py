"""Segmentation of unlabelled scans: pants or skirt, decided by the garment models."""
import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from smplicit_fit.fitting.segment import lower_garment_by_models
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.garment_classes import LABELS
from smplicit_fit.wardrobe import scans

OPTIONS = dict(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=12000, shoes_probability=0.0,
               hair_probability=0.0, two_layers_probability=0.0)


def _scan(anny_body, seed, skirt):
    made = scans.make_scan(anny_body, np.random.default_rng(seed), scans.ScanOptions(skirt_probability=float(skirt), **OPTIONS))
    normals = trimesh.Trimesh(made.vertices, made.faces, process=False).vertex_normals
    return made, ScanTarget(made.vertices, np.asarray(normals), made.labels, cKDTree(made.vertices))


@pytest.mark.parametrize("seed,skirt", [(5, True), (6, False)])
def test_the_lower_garment_is_the_class_whose_model_explains_it(anny_body, seed, skirt):
    made, target = _scan(anny_body, seed, skirt)
    truth = "skirt" if skirt else "pants"
    wrong = "pants" if skirt else "skirt"
    assert (target.labels == LABELS[truth]).sum() > 500
    state = FitState.start(anny_body, made.body_shape, made.body_pose)
    labels = target.labels.copy()
    labels[labels == LABELS[truth]] = LABELS[wrong]  # a segmentation that guessed the other class
    decided, errors = lower_garment_by_models(anny_body, state, target, labels, np.random.default_rng(0))
    assert set(errors) == {"pants", "skirt"}
    assert errors[truth] < errors[wrong]
    assert np.all(decided[target.labels == LABELS[truth]] == LABELS[truth])
    assert np.all(decided[target.labels == LABELS["upper"]] == LABELS["upper"])
