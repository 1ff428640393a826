"""Checks on meshes shared by the tests."""
import numpy as np
import trimesh


def edge_stretch(canonical, posed, faces):
    """Each edge's posed length over its canonical length."""
    edges = trimesh.Trimesh(canonical, faces, process=False).edges_unique
    return np.linalg.norm(posed[edges[:, 0]] - posed[edges[:, 1]], axis=1) / np.linalg.norm(
        canonical[edges[:, 0]] - canonical[edges[:, 1]], axis=1)


def validator_problems(glb_path) -> list:
    """The Khronos glTF validator's errors and warnings on a GLB file (a test that calls this skips, saying
    why, where the validator is not installed: `make test-tools`)."""
    import pytest

    from smplicit_fit.avatar import consumers

    if consumers.validator_available():
        pytest.skip(consumers.validator_available())
    with open(glb_path, "rb") as handle:
        report = consumers.validate_glb(handle.read())
    return [f"{m['code']}: {m['message']} ({m.get('pointer')})" for m in report["messages"] if m["severity"] <= 1]
