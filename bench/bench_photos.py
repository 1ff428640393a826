"""Photos to avatar on the wardrobe's synthetic photo sets (medians; JSON in bench/results/photos.json).

Per set: the time of each step (read, extract, match, map, masks, dense, colour, fit), the views registered,
the camera centres' error after a similarity alignment to the true cameras (% of the subject's height), the
focal length's error, the person surface's accuracy and completeness (share within 10 mm, both ways, after
that alignment), and the body and garment errors as the scan benchmark measures them. The same subjects
are also fitted from their exact scans, unlabelled as the photos path is, so the photo path's loss shows.

Targets (issue 35): >= 90% of views registered; camera centres within 1% of the height; focal within 1%;
body error <= 1.5x the exact scan's; visible garment points within 10 mm of their fitted garment on average;
30 photos of about 1 MP end to end in <= 5 min.

Run: python bench/bench_photos.py [--sets 4] [--views 30] [--size 1152] [--masks detected|truth] [--seed 0]
     [--data DIR]   (a `smplicit-fit wardrobe --photos` folder to use instead of making sets)
"""
import argparse
import dataclasses
import json
import os
import sys
import tempfile
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import StolenShare, write_result  # noqa: E402

from smplicit_fit.bench import metrics  # noqa: E402
from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.fitting.fit import fit_scan  # noqa: E402
from smplicit_fit.fitting.fit_photos import fit_photos  # noqa: E402
from smplicit_fit.garment_classes import LABELS  # noqa: E402
from smplicit_fit.geometry.transforms import similarity_transform  # noqa: E402
from smplicit_fit.scans import read_scan  # noqa: E402
from smplicit_fit.wardrobe.photos import PhotoOptions, make_photo_set, write_photo_set  # noqa: E402
from smplicit_fit.wardrobe.scan_folder import read_truth  # noqa: E402

WITHIN_MM = 10.0


def make_sets(folder, count, views, size, seed):
    body = load_body_model("anny")
    options = PhotoOptions(views=views, long_side=size)
    for k in range(count):
        scan, photo_set = make_photo_set(body, np.random.default_rng([seed, 3, k]), options)
        write_photo_set(os.path.join(folder, f"set_{k:03d}"), scan, photo_set, body.name, seed=[seed, 3, k])
    return sorted(os.path.join(folder, n) for n in os.listdir(folder) if n.startswith("set_"))


def score_set(folder, masks: str, seed: int) -> dict:
    with open(os.path.join(folder, "truth", "cameras.json")) as handle:
        truth = json.load(handle)
    height = float(truth["subject_height"])
    truth_views = {v["image"]: v for v in truth["views"]}
    started = time.perf_counter()
    with StolenShare() as stolen:
        result = fit_photos(os.path.join(folder, "images"), height=height, seed=seed,
                            masks=os.path.join(folder, "truth", "masks") if masks == "truth" else None)
    seconds = time.perf_counter() - started
    photo_scan, outfit = result.photo_scan, result.outfit
    names = [v.name for v in photo_scan.views]
    ours = np.array([v.center for v in photo_scan.views])
    true_centres = np.array([truth_views[n]["center"] for n in names])
    scale, R, t = similarity_transform(ours, true_centres)

    def to_truth(points):
        return scale * points @ R.T + t

    centre_error = np.linalg.norm(to_truth(ours) - true_centres, axis=1)
    working_scale = photo_scan.photos[0].scale
    true_focal = float(np.array(truth["views"][0]["K"])[0, 0]) * working_scale
    scan_folder = os.path.join(folder, "truth", "scan")
    truth_scan = read_scan(os.path.join(scan_folder, "scan.ply"), up="+y", units="m")
    arrays, _, _ = read_truth(scan_folder)
    true_vertices, true_faces, true_labels = truth_scan.points, truth_scan.faces, truth_scan.labels
    surface = to_truth(photo_scan.vertices)
    accuracy = metrics.points_to_surface(surface, true_vertices, true_faces)
    completeness = metrics.points_to_surface(true_vertices, surface, photo_scan.faces)
    body = to_truth(outfit.body_vertices)  # the outfit is in the photo set's world frame
    row = {
        "name": os.path.basename(folder),
        "photos": len(truth["views"]),
        "registered": len(names),
        "seconds": {**photo_scan.seconds, "fit": outfit.info["seconds"], "total": seconds},
        "cpu_stolen_share": stolen.share,
        "centre_error_pct_height_median": float(100 * np.median(centre_error) / height),
        "centre_error_pct_height_max": float(100 * centre_error.max() / height),
        "focal_error_pct": float(100 * abs(photo_scan.views[0].K[0, 0] / true_focal - 1)),
        "scale_error_pct": float(100 * abs(scale - 1)),
        "surface_accuracy_within_10mm": float(np.mean(accuracy * 1000 <= WITHIN_MM)),
        "surface_completeness_within_10mm": float(np.mean(completeness * 1000 <= WITHIN_MM)),
        "surface_accuracy_mm_mean": float(1000 * accuracy.mean()),
        # Where the hull is wrong: completeness per true label (hands and feet are skin and shoes, the bulges
        # between arms and torso or between the legs show in the upper garment, pants and skirt).
        "surface_completeness_within_10mm_by_label": {
            name: float(np.mean(completeness[true_labels == value] * 1000 <= WITHIN_MM))
            for name, value in LABELS.items() if np.sum(true_labels == value) >= 200},
        "body_error_mm": float(1000 * np.linalg.norm(body - arrays["body_vertices"], axis=1).mean()),
        "scan_to_garment_mm": _garment_errors(outfit, to_truth, true_vertices, true_labels),
        "fitted": [g.cls for g in outfit.garments],
        "true_classes": sorted({c for c, v in LABELS.items() if c != "skin" and np.sum(true_labels == v) >= 200}),
    }
    exact = fit_scan(scan=dataclasses.replace(truth_scan, labels=None), recipe="scan", seed=seed)
    row["exact_scan"] = {
        "seconds": exact.info["seconds"],
        "body_error_mm": float(1000 * np.linalg.norm(exact.body_vertices - arrays["body_vertices"], axis=1).mean()),
        "scan_to_garment_mm": _garment_errors(exact, lambda p: p, true_vertices, true_labels),
    }
    row["body_error_ratio"] = row["body_error_mm"] / row["exact_scan"]["body_error_mm"]
    return row


def _garment_errors(outfit, to_truth, true_vertices, true_labels) -> dict:
    """Per fitted class: mean distance (mm) from the true scan's points of that class to the fitted garment."""
    errors = {}
    for garment in outfit.garments:
        points = true_vertices[true_labels == LABELS[garment.cls]]
        if len(points):
            errors[garment.cls] = metrics.mean_mm(metrics.points_to_surface(points, to_truth(garment.vertices),
                                                                            garment.faces))
    return errors


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sets", type=int, default=4)
    parser.add_argument("--views", type=int, default=30)
    parser.add_argument("--size", type=int, default=1152)
    parser.add_argument("--masks", choices=("detected", "truth"), default="detected")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", help="a `smplicit-fit wardrobe --photos` folder to use instead of making sets")
    args = parser.parse_args()
    torch.set_num_threads(2)
    if args.data:
        folders = sorted(os.path.join(args.data, n) for n in os.listdir(args.data) if n.startswith("set_"))
        folders = folders[: args.sets]
    else:
        folders = make_sets(tempfile.mkdtemp(prefix="bench-photos-"), args.sets, args.views, args.size,
                            1000 + args.seed)
    rows = []
    for folder in folders:
        row = score_set(folder, args.masks, args.seed)
        rows.append(row)
        print(f"{row['name']}: {row['registered']}/{row['photos']} registered, centres "
              f"{row['centre_error_pct_height_median']:.3f}% of height, focal {row['focal_error_pct']:.3f}%, "
              f"surface {row['surface_accuracy_within_10mm']:.0%}/{row['surface_completeness_within_10mm']:.0%} "
              f"within 10 mm, body {row['body_error_mm']:.1f} mm (exact scan "
              f"{row['exact_scan']['body_error_mm']:.1f}), garments "
              + ", ".join(f"{c} {d:.1f}" for c, d in row["scan_to_garment_mm"].items())
              + f"; {row['seconds']['total']:.0f} s", flush=True)
    per_class = {}
    for row in rows:
        for cls, value in row["scan_to_garment_mm"].items():
            per_class.setdefault(cls, []).append(value)
    steps = sorted({k for r in rows for k in r["seconds"]})
    summary = {
        "registered_share_median": float(np.median([r["registered"] / r["photos"] for r in rows])),
        "centre_error_pct_height_median": float(np.median([r["centre_error_pct_height_median"] for r in rows])),
        "focal_error_pct_median": float(np.median([r["focal_error_pct"] for r in rows])),
        "surface_accuracy_within_10mm_median": float(np.median([r["surface_accuracy_within_10mm"] for r in rows])),
        "surface_completeness_within_10mm_median": float(np.median([r["surface_completeness_within_10mm"]
                                                                    for r in rows])),
        "body_error_mm_median": float(np.median([r["body_error_mm"] for r in rows])),
        "exact_scan_body_error_mm_median": float(np.median([r["exact_scan"]["body_error_mm"] for r in rows])),
        "body_error_ratio_median": float(np.median([r["body_error_ratio"] for r in rows])),
        "scan_to_garment_mm_median": {c: float(np.median(v)) for c, v in per_class.items()},
        "seconds_median": {k: float(np.median([r["seconds"][k] for r in rows if k in r["seconds"]])) for k in steps},
        "targets": {"registered_share": 0.9, "centre_error_pct_height": 1.0, "focal_error_pct": 1.0,
                    "body_error_ratio": 1.5, "scan_to_garment_mm": WITHIN_MM, "total_seconds_30_photos": 300},
    }
    print(json.dumps(summary, indent=1))
    # Detected masks are the product's numbers; exact masks (--masks truth) show what the rest of the path does.
    data = os.path.abspath(args.data) if args.data else f"made, seed {1000 + args.seed}"
    write_result("photos" if args.masks == "detected" else "photos_truth_masks",
                 {"data": data, "views": args.views, "size": args.size, "masks": args.masks, "sets": rows,
                  "summary": summary})


if __name__ == "__main__":
    main()
