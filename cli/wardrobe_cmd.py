"""`smplicit-fit wardrobe`: synthesize procedural garments (training data) and labelled scans (test data)."""
import json
import os

import numpy as np

from smplicit_fit import render
from smplicit_fit.body import load_body_model
from smplicit_fit.errors import InputError
from smplicit_fit.wardrobe import catalog, contact_sheet, dataset, scans
from smplicit_fit.wardrobe.scan_folder import write_scan_folder

from .output import staged_output
from .progress import Progress


def add_arguments(parser):
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--n", type=int, default=0, help="number of garments to make")
    parser.add_argument(
        "--classes", default=",".join(catalog.CATALOG),
        help=f"garment classes, comma separated (default: all of {','.join(catalog.CATALOG)})"
    )
    parser.add_argument("--scans", type=int, default=0, help="number of labelled scans to make")
    parser.add_argument("--points", type=int, default=dataset.SAMPLE_POINTS, help="distance samples per garment")
    parser.add_argument("--per-body", type=int, default=8, help="garments per body shape (default 8)")
    parser.add_argument("--noise", type=float, default=0.001, help="scan noise along normals, metres (default 0.001)")
    parser.add_argument("--holes", type=int, default=2, help="holes punched in each scan (default 2)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    progress = Progress(args.quiet)
    classes = [c.strip() for c in args.classes.split(",") if c.strip()]
    unknown = [c for c in classes if c not in catalog.CATALOG]
    if unknown:
        raise InputError(f"unknown garment class(es) {', '.join(unknown)}; choose from {', '.join(catalog.CATALOG)}")
    if args.n < 0 or args.scans < 0 or (args.n == 0 and args.scans == 0):
        raise InputError("nothing to make: pass --n N (garments) and/or --scans N (labelled scans)")
    if args.points < 1000:
        raise InputError("--points must be at least 1000")
    body = load_body_model(args.body)
    with staged_output(args.out, args.force) as staging:
        if args.n:
            garment_dir = os.path.join(staging, "garments")
            with progress.bar(args.n, "garments", unit="garment") as bar:
                entries = dataset.generate_garments(
                    garment_dir, args.n, classes, seed=args.seed, jobs=args.jobs, garments_per_body=args.per_body,
                    n_points=args.points, body_spec=args.body, on_progress=bar.update,
                )
            sheet = os.path.join(staging, "garments.png")
            contact_sheet.write_contact_sheet(sheet, body, garment_dir, entries)
            progress.say(f"{len(entries)} garments in {args.out}/garments/, contact sheet {args.out}/garments.png")
        if args.scans:
            _make_scans(body, args, staging, progress)
    return 0


def _one_scan(task):
    """Worker: make scan k and write its folder; returns its contact-sheet tile and index record."""
    body_spec, seed, k, folder, noise, holes = task
    import torch

    torch.set_num_threads(1)
    body = load_body_model(body_spec)
    scan = scans.make_scan(body, np.random.default_rng([seed, 2, k]), scans.ScanOptions(noise=noise, holes=holes))
    name = f"scan_{k:03d}"
    write_scan_folder(os.path.join(folder, name), scan, body.name, seed=[seed, 2, k])
    colours = render.label_colors(scan.labels)
    drawable = render.Drawable(scan.vertices, scan.faces, vertex_colors=colours)
    tile = render.hstack(render.render_views([drawable], ("front", "back"), 240))
    record = {"name": name, "outfit": [[g["class"], g["type"]] for g in scan.outfit], "vertices": len(scan.vertices)}
    return k, tile, record


def _make_scans(body, args, staging, progress):
    folder = os.path.join(staging, "scans")
    os.makedirs(folder, exist_ok=True)
    tasks = [(args.body, args.seed, k, folder, args.noise, args.holes) for k in range(args.scans)]
    results = []
    with progress.bar(args.scans, "scans", unit="scan") as bar:
        for result in dataset.parallel_map(_one_scan, tasks, args.jobs):
            results.append(result)
            bar.update(1)
    results.sort(key=lambda r: r[0])
    captions = [f"{r[2]['name']}: " + "+".join(t for _, t in r[2]["outfit"]) for r in results]
    sheet = render.contact_sheet([r[1] for r in results], 4, captions, tile_height=240)
    render.save_png(os.path.join(staging, "scans.png"), sheet)
    with open(os.path.join(folder, "index.json"), "w") as handle:
        json.dump({"seed": args.seed, "scans": [r[2] for r in results]}, handle, indent=1)
    progress.say(f"{args.scans} labelled scans in {args.out}/scans/, contact sheet {args.out}/scans.png")
