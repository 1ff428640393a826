import numpy as np
import torch
from scipy.spatial import cKDTree

from smplicit_fit.fitting.losses import CM2, BodyTerms, geman_mcclure, vertex_normals
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget

# Metres between the body and the scan made from it: small, as the body's fingers are thinner than two of it.
OFFSET = 0.005


def _scan_around(body, state, offset):
    """A skin-labelled scan of the body's own vertices moved `offset` along their normals (out if > 0)."""
    with torch.no_grad():
        vertices = state.body_output().vertices[0]
        normals = vertex_normals(vertices, torch.as_tensor(body.faces)).numpy()
    points = vertices.numpy() + offset * normals
    return ScanTarget(points, normals, np.zeros(len(points), np.uint8), cKDTree(points))


def test_inside_and_coverage_terms_measure_the_gap_to_the_scan(anny_body):
    """A body OFFSET outside its scan costs the inside and the coverage term each about the robust value of
    OFFSET (a little less: in creases and on the fingers a neighbour's moved vertex lies nearer); a body
    OFFSET inside it costs no inside term and the same coverage. Both terms share one draw of body vertices
    and one scan query, which must not mix their meanings up."""
    state = FitState.start(anny_body)
    weights = {"inside": 1.0, "coverage": 1.0}
    expected = float(CM2 * geman_mcclure(torch.tensor(OFFSET), 0.03))
    rng = np.random.default_rng(0)
    outside = BodyTerms(anny_body, _scan_around(anny_body, state, -OFFSET))(state, weights, rng, 3000, 0.03)
    inside = BodyTerms(anny_body, _scan_around(anny_body, state, OFFSET))(state, weights, rng, 3000, 0.03)
    assert abs(float(outside["inside"]) - expected) < 0.25 * expected
    assert abs(float(outside["coverage"]) - expected) < 0.15 * expected
    assert float(inside["inside"]) < 0.05 * expected
    assert abs(float(inside["coverage"]) - expected) < 0.15 * expected


def test_skin_term_pulls_the_body_onto_the_scan(anny_body):
    """One gradient step on the translation of a body 2 cm beside its own scan lowers the skin term: the
    point-to-plane gradient survives the normals being held fixed within a step."""
    state = FitState.start(anny_body)
    target = _scan_around(anny_body, state, 0.0)
    with torch.no_grad():
        state.translation += torch.tensor([[0.02, 0.0, 0.0]], dtype=state.translation.dtype)
    terms = BodyTerms(anny_body, target)
    state.free(["translation"])
    before = terms(state, {"skin": 1.0}, np.random.default_rng(0), 3000, 0.03)["skin"]
    before.backward()
    assert state.translation.grad[0, 0] > 0  # downhill is back towards the scan (-x)
    with torch.no_grad():
        state.translation -= 0.01 * state.translation.grad / state.translation.grad.norm()
    after = terms(state, {"skin": 1.0}, np.random.default_rng(0), 3000, 0.03)["skin"]
    assert float(after.detach()) < 0.8 * float(before.detach())
