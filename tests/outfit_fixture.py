"""An outfit made from the garment models' prototypes on a posed body, without a fit (a few seconds): what
the avatar, repose and edit tests start from."""
import numpy as np
import torch

from smplicit_fit.body import JOINT_INDEX
from smplicit_fit.garments.generate import garment_mesh, pose_mesh
from smplicit_fit.garments.model import load_garment_model
from smplicit_fit.outfit import GarmentFit, Outfit

RESOLUTION = 96  # coarse and quick; edit extracts again at the resolution the outfit records
GARMENTS = {"upper": "tshirt", "pants": "trousers"}


def make_outfit(body, garments=GARMENTS, to_scan=None, colours=False) -> Outfit:
    """Body (default shape, arms part way down, one knee bent) and the prototypes `garments` {class: name};
    to_scan (4, 4) maps the canonical frame to the pretend scan's (identity by default)."""
    shape = body.default_shape()
    pose = body.pose_preset("a_pose", shape)
    pose[0, JOINT_INDEX["left_knee"], 0] = 0.3
    translation = torch.tensor([[0.02, 1.0, -0.01]], dtype=body.dtype)
    to_scan = np.eye(4) if to_scan is None else np.asarray(to_scan, np.float64)

    def scan_frame(points):
        return points @ to_scan[:3, :3].T + to_scan[:3, 3]

    fits = []
    for cls, prototype in garments.items():
        model = load_garment_model(cls)
        z = model.latent.prototypes[prototype]
        canonical = garment_mesh(model, body, shape, torch.as_tensor(z), resolution=RESOLUTION)
        posed = pose_mesh(model, body, canonical, shape, pose, translation)
        rgb = np.tile(np.array([[30, 160, 90]], np.uint8), (len(posed.vertices), 1)) if colours else None
        fits.append(GarmentFit(cls, list(map(float, z)), model.cut_dim, scan_frame(posed.vertices), posed.faces,
                               canonical.vertices, canonical.faces, model.pose_kind, {}, rgb))
    with torch.no_grad():
        posed_body = body.forward(shape, pose, translation).vertices[0].double().numpy()
        canonical_body = body.canonical(shape, "t_pose")[0].double().numpy()
    info = {"recipe": {"name": "prototypes", "stages": [{"kind": "extract", "resolution": RESOLUTION}]},
            "source": "prototypes", "notes": []}
    return Outfit(body.name, shape[0].tolist(), pose[0].tolist(), translation[0].tolist(), to_scan,
                  scan_frame(posed_body), body.faces, canonical_body, fits, None, info)
