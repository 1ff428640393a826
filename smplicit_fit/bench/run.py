"""The benchmark run: make or read the scans, fit and score each with every method, write the report.

Scans are processed in `jobs` worker processes; each writes nothing but its scores and tiles, the parent
writes the report. Data made here is Sizer-like: near-A-pose bodies of varied shape in short- or
long-sleeve tops, trousers, shorts or skirts, some with shoes and hair, closed scanner-like surfaces with
noise and small holes.
"""
import os

import numpy as np
import torch

from .. import __version__, render
from ..body import load_body_model
from ..garment_classes import LABELS
from ..geometry.transforms import apply_transform
from ..wardrobe import scans as wardrobe_scans
from ..wardrobe.dataset import parallel_map
from ..wardrobe.scan_folder import read_truth, write_scan_folder
from .evaluate import evaluate_scan
from .machine import describe_machine
from .metrics import points_to_surface

SIZER_LIKE = wardrobe_scans.ScanOptions(noise=0.001, holes=2, two_layers_probability=0.1, skirt_probability=0.25)


def sleeve_type(outfit: dict) -> str:
    """'long' when the (outer) upper garment's sleeves reach past the elbow, else 'short'."""
    sleeves = [g["params"].get("sleeve", 0) for g in outfit["garments"] if g["class"] == "upper"]
    return "long" if sleeves and max(sleeves) >= 0.6 else "short"


def _make_one(task):
    body_spec, seed, k, folder, options = task
    torch.set_num_threads(1)
    body = load_body_model(body_spec)
    scan = wardrobe_scans.make_scan(body, np.random.default_rng([seed, 3, k]), options)
    write_scan_folder(os.path.join(folder, f"scan_{k:03d}"), scan, body.name, seed=[seed, 3, k])
    return k


def make_data(folder: str, count: int, seed: int, jobs: int, body_spec="anny", on_progress=None, options=SIZER_LIKE):
    os.makedirs(folder, exist_ok=True)
    tasks = [(body_spec, seed, k, folder, options) for k in range(count)]
    for _ in parallel_map(_make_one, tasks, jobs):
        if on_progress:
            on_progress(1)
    return sorted(os.path.join(folder, name) for name in os.listdir(folder) if name.startswith("scan_"))


def _fit(scan, recipe):
    from ..fitting.fit import fit_scan

    return fit_scan(scan=scan, recipe=recipe, seed=0)


def _score_one(task):
    folder, kind, threads, recipes = task
    torch.set_num_threads(threads)
    from ..scans import read_scan

    if kind == "sizer":
        from .sizer import read_sizer_scan

        sizer = read_sizer_scan(folder)
        scan = _scan_from_arrays(sizer.vertices, sizer.faces, sizer.labels, folder)
        truth_classes = sorted({c for c in ("upper", "pants") if np.any(sizer.labels == LABELS[c])})
        truth_body, sleeves = None, "unknown"
    else:
        scan = read_scan(os.path.join(folder, "scan.ply"))
        arrays, _, outfit = read_truth(folder)
        truth_body = arrays["body_vertices"].astype(np.float64)
        truth_classes = sorted({g["class"] for g in outfit["garments"]})
        sleeves = sleeve_type(outfit)
    results, outfits = evaluate_scan(scan, truth_body, truth_classes, _fit, recipes=recipes)
    tile = _tile(scan, outfits["smplicit-fit"])
    row = {"name": os.path.basename(folder), "sleeves": sleeves, "truth_classes": truth_classes, "methods": results}
    return row, tile


def _scan_from_arrays(vertices, faces, labels, source):
    """The project's Scan for arrays in a file's frame, through the reader, so units and up axis are handled
    as for any scan file."""
    import tempfile

    from ..scans import read_scan, write_scan_ply

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scan.ply")
        write_scan_ply(path, vertices, faces, labels=labels)
        scan = read_scan(path)
    scan.source = source
    return scan


def _tile(scan, outfit, height=260):
    """scan | fit | error heat map (scan points coloured by distance to their garment's fitted surface)."""
    to_canonical = np.linalg.inv(outfit.to_scan)

    def canonical(v):
        return apply_transform(to_canonical, v)

    colours = render.label_colors(scan.labels)
    scan_view = [render.Drawable(scan.points, scan.faces, vertex_colors=colours)]
    fit_view = [render.Drawable(canonical(outfit.body_vertices), outfit.body_faces, color=render.PALETTE["skin"])]
    fit_view += [render.Drawable(canonical(g.vertices), g.faces, color=render.PALETTE[g.cls]) for g in outfit.garments]
    error = np.zeros(len(scan.points))
    for g in outfit.garments:
        mask = scan.labels == LABELS[g.cls]
        error[mask] = points_to_surface(scan.points[mask], canonical(g.vertices), g.faces)
    heat = [render.Drawable(scan.points, scan.faces, vertex_colors=render.heat_colors(error, 0.02))]
    bounds = (scan.points.min(0) - 0.05, scan.points.max(0) + 0.05)
    return render.hstack([render.render(v, "front", height, bounds=bounds) for v in (scan_view, fit_view, heat)])


def machine_info(jobs: int) -> dict:
    return {**describe_machine(), "smplicit_fit": __version__, "jobs": jobs}


def run_bench(
    out_dir: str, folders: list, kind: str, jobs: int, on_progress=None, settings=None, recipes=("scan", "scan-fast")
):
    """Score every scan folder and write report.md, report.json, table2.png and contact_sheet.png."""
    from .report import write_report

    rows, tiles = [], []
    threads = 1 if jobs > 1 else 2
    for row, tile in parallel_map(_score_one, [(f, kind, threads, tuple(recipes)) for f in folders], jobs):
        rows.append(row)
        tiles.append((row["name"], tile))
        if on_progress:
            on_progress(1)
    order = np.argsort([r["name"] for r in rows])
    rows = [rows[i] for i in order]
    tiles = sorted(tiles)
    titles = [f"{n}: scan | fit | error (0-20 mm)" for n, _ in tiles]
    render.save_png(os.path.join(out_dir, "contact_sheet.png"), render.contact_sheet([t for _, t in tiles], 2, titles))
    settings = dict(settings or {}, recipes=list(recipes))
    return write_report(out_dir, rows, machine_info(jobs), settings)

