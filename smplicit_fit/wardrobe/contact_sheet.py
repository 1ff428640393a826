"""A grid of renders of wardrobe samples, so a person can check their variety at a glance."""
import os

import numpy as np
import torch

from .. import render
from . import storage

CLASS_COLOR = {"upper": "upper", "pants": "pants", "skirt": "skirt", "shoes": "shoes", "hair": "hair"}


def garment_tile(body, arrays, height=200):
    """Front and side render of one sample on its body, framed on the garment."""
    shape = torch.as_tensor(arrays["body_shape"], dtype=body.dtype)[None]
    pose = str(arrays["pose"])
    with torch.no_grad():
        body_vertices = body.canonical(shape, pose)[0].numpy()
    vertices = arrays["garment_vertices"].astype(np.float64)
    faces = arrays["garment_faces"]
    cls = str(arrays["cls"])
    drawables = [
        render.Drawable(body_vertices, body.faces, color=render.PALETTE["skin"]),
        render.Drawable(vertices, faces, color=render.PALETTE[CLASS_COLOR[cls]]),
    ]
    margin = 0.12 if cls in ("shoes", "hair") else 0.08
    bounds = (vertices.min(0) - margin, vertices.max(0) + margin)
    return render.hstack(render.render_views(drawables, ("front", "side"), height, bounds=bounds))


def write_contact_sheet(path, body, sample_dir, entries, columns=6, height=200, limit=60):
    tiles, captions = [], []
    for entry in entries[:limit]:
        arrays = storage.read_npz(os.path.join(sample_dir, entry["file"]))
        tiles.append(garment_tile(body, arrays, height))
        captions.append(f"{entry['index']} {entry['class']}/{entry['type']}")
    if tiles:
        render.save_png(path, render.contact_sheet(tiles, columns, captions, tile_height=height))
    return path
