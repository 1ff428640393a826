"""`smplicit-fit wardrobe`: synthesize procedural garments (training data), labelled scans and photo sets
(test data)."""
import json
import os

import numpy as np

from smplicit_fit import render
from smplicit_fit.body import load_body_model
from smplicit_fit.errors import InputError
from smplicit_fit.staging import staged_output
from smplicit_fit.wardrobe import catalog, contact_sheet, dataset, photos, scans
from smplicit_fit.wardrobe.scan_folder import write_scan_folder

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
    parser.add_argument("--photos", type=int, default=0,
                        help="number of photo sets to make (a phone's photos around a dressed person, with truth)")
    parser.add_argument("--views", type=int, default=24, help="photos per photo set (default 24)")
    parser.add_argument("--rings", type=int, default=1, help="camera rings at different heights, 1-3 (default 1)")
    parser.add_argument("--size", type=int, default=1152,
                        help="photo long side in pixels, portrait 3:4, 320-2000 (default 1152: 864x1152)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    progress = Progress(args.quiet)
    classes = [c.strip() for c in args.classes.split(",") if c.strip()]
    unknown = [c for c in classes if c not in catalog.CATALOG]
    if unknown:
        raise InputError(f"unknown garment class(es) {', '.join(unknown)}; choose from {', '.join(catalog.CATALOG)}")
    if args.n < 0 or args.scans < 0 or args.photos < 0 or (args.n == 0 and args.scans == 0 and args.photos == 0):
        raise InputError("nothing to make: pass --n N (garments), --scans N (labelled scans) and/or --photos N "
                         "(photo sets)")
    if args.photos:
        _check_photo_options(args)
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
        if args.photos:
            _make_photo_sets(args, staging, progress)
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


def _in_parallel(worker, tasks, jobs: int, bar) -> list:
    """The workers' results (each led by its index k) in index order, the bar counting them as they finish."""
    results = []
    with bar:
        for result in dataset.parallel_map(worker, tasks, jobs):
            results.append(result)
            bar.update(1)
    return sorted(results, key=lambda r: r[0])


def _make_scans(body, args, staging, progress):
    folder = os.path.join(staging, "scans")
    os.makedirs(folder, exist_ok=True)
    tasks = [(args.body, args.seed, k, folder, args.noise, args.holes) for k in range(args.scans)]
    results = _in_parallel(_one_scan, tasks, args.jobs, progress.bar(args.scans, "scans", unit="scan"))
    captions = [f"{r[2]['name']}: " + "+".join(t for _, t in r[2]["outfit"]) for r in results]
    sheet = render.contact_sheet([r[1] for r in results], 4, captions, tile_height=240)
    render.save_png(os.path.join(staging, "scans.png"), sheet)
    with open(os.path.join(folder, "index.json"), "w") as handle:
        json.dump({"seed": args.seed, "scans": [r[2] for r in results]}, handle, indent=1)
    progress.say(f"{args.scans} labelled scans in {args.out}/scans/, contact sheet {args.out}/scans.png")


def _check_photo_options(args):
    if not 320 <= args.size <= 2000:
        raise InputError(f"--size {args.size} is out of range: give the photos' long side as 320-2000 pixels")
    if not 1 <= args.rings <= 3:
        raise InputError(f"--rings {args.rings} is out of range: give 1, 2 or 3 camera rings")
    if not 3 * args.rings <= args.views <= 200:
        raise InputError(f"--views {args.views} is out of range: give {3 * args.rings}-200 photos per set "
                         f"(3 or more per ring)")


def _one_photo_set(task):
    """Worker: make photo set k (a new person and its photos) and write its folder; returns contact-sheet tiles
    of a few views and its index record."""
    body_spec, seed, k, folder, views, rings, size = task
    import torch

    torch.set_num_threads(1)
    body = load_body_model(body_spec)
    options = photos.PhotoOptions(views=views, rings=rings, long_side=size)
    scan, photo_set = photos.make_photo_set(body, np.random.default_rng([seed, 3, k]), options)
    name = f"set_{k:03d}"
    photos.write_photo_set(os.path.join(folder, name), scan, photo_set, body.name, seed=[seed, 3, k])
    shown = sorted({round(i * views / 4) % views for i in range(4)})
    tiles = [photo_set.images[i] for i in shown]
    captions = [f"{name} {photos.view_name(i)}" for i in shown]
    record = {"name": name, "outfit": [[g["class"], g["type"]] for g in scan.outfit], "views": views,
              "subject_height": photo_set.subject_height, "floor_y": photo_set.floor_y}
    return k, tiles, captions, record


def _make_photo_sets(args, staging, progress):
    tasks = [(args.body, args.seed, k, staging, args.views, args.rings, args.size) for k in range(args.photos)]
    results = _in_parallel(_one_photo_set, tasks, args.jobs, progress.bar(args.photos, "photo sets", unit="set"))
    tiles = [tile for r in results for tile in r[1]]
    captions = [caption for r in results for caption in r[2]]
    sheet = render.contact_sheet(tiles, 4, captions, tile_height=320)
    render.save_png(os.path.join(staging, "photos.png"), sheet)
    width, height = photos.PhotoOptions(long_side=args.size).image_size
    with open(os.path.join(staging, "index.json"), "w") as handle:
        json.dump({"seed": args.seed, "views": args.views, "rings": args.rings, "size": args.size,
                   "width": width, "height": height, "sets": [r[3] for r in results]}, handle, indent=1)
    progress.say(f"{args.photos} photo sets in {args.out}/set_*/, contact sheet {args.out}/photos.png")
