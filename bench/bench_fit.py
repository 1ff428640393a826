"""Scan fitting on wardrobe scans (medians; JSON in bench/results/fit.json).

1. Default and fast recipes on 50k-vertex labelled scans with 3-4 garments: time (targets <= 90 s and
   <= 45 s), mean scan -> garment distance per class (targets <= 6 mm upper and pants, <= 10 mm skirt,
   shoes, hair) and body-under-clothing vertex error (target <= 20 mm).
2. Arbitrary yaw and either up axis: the body stages of the default recipe on scans turned about the
   vertical by a random angle, half of them also upside down; success = body error <= 40 mm (target >= 95%).
3. Automatic segmentation of unlabelled scans: share of vertices labelled as in the ground truth (>= 85%).

Each fit's row also keeps its CPU seconds (forked tasks included) and every stage's seconds; with
SMPLICIT_FIT_PROCESSES=1 the fits run as a batch worker runs them, never forking.
Run: python bench/bench_fit.py [--scans 6] [--robust 20] [--segment 8] [--seed 0] [--data SCANS]
A part given a count of 0 is not run; its rows are kept from the previous bench/results/fit.json.
"""
import argparse
import dataclasses
import json
import os
import resource
import sys
import tempfile
import time

import numpy as np
import torch
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import StolenShare, write_result  # noqa: E402

from smplicit_fit.bench.run import make_data  # noqa: E402
from smplicit_fit.fitting.fit import fit_scan  # noqa: E402
from smplicit_fit.fitting.recipe import load_recipe  # noqa: E402
from smplicit_fit.scans import read_scan  # noqa: E402
from smplicit_fit.wardrobe.scan_folder import read_truth  # noqa: E402

TARGET_MM = {"upper": 6.0, "pants": 6.0, "skirt": 10.0, "shoes": 10.0, "hair": 10.0}


def body_error_mm(outfit, truth_vertices, to_file=np.eye(4)):
    """Mean vertex distance (mm) in the scan file's frame."""
    truth = truth_vertices @ to_file[:3, :3].T + to_file[:3, 3]
    return float(1000 * np.linalg.norm(outfit.body_vertices - truth, axis=1).mean())


def turned(scan, yaw: float, upside_down: bool):
    """The scan as if its file had been turned: canonical points rotated, to_source following."""
    rotation = Rotation.from_rotvec([0.0, yaw, 0.0]) * (
        Rotation.from_rotvec([np.pi, 0, 0]) if upside_down else Rotation.identity())
    matrix = np.eye(4)
    matrix[:3, :3] = rotation.as_matrix()
    points = rotation.apply(scan.points)
    normals = None if scan.normals is None else rotation.apply(scan.normals)
    to_source = scan.to_source @ np.linalg.inv(matrix)
    return dataclasses.replace(scan, points=points, normals=normals, to_source=to_source), matrix


def cpu_seconds() -> float:
    """CPU time (s) of this process's threads and of its finished children (a fit's forked tasks): on a
    machine shared with other work, the work a fit did, where its wall time also counts the waits."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def _median_or_none(values):
    values = [v for v in values if v is not None]
    return float(np.median(values)) if values else None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scans", type=int, default=6)
    parser.add_argument("--robust", type=int, default=20)
    parser.add_argument("--segment", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", help="a folder of wardrobe scans to use (e.g. a `smplicit-fit bench` run's scans/) "
                                       "instead of making them")
    args = parser.parse_args()
    torch.set_num_threads(2)
    count = max(args.scans, args.segment, min(args.robust, 10))
    if args.data:
        folders = sorted(os.path.join(args.data, n) for n in os.listdir(args.data) if n.startswith("scan_"))[:count]
    else:
        folders = make_data(os.path.join(tempfile.mkdtemp(prefix="bench-fit-"), "scans"), count, seed=1000 + args.seed,
                            jobs=2)
    result = {"data": os.path.abspath(args.data) if args.data else f"made, seed {1000 + args.seed}",
              "scans": [], "robust": [], "segment": []}

    for folder in folders[: args.scans]:
        scan = read_scan(os.path.join(folder, "scan.ply"))
        arrays, _, outfit_truth = read_truth(folder)
        row = {"name": os.path.basename(folder), "vertices": len(scan.points),
               "garments": [g["class"] for g in outfit_truth["garments"]]}
        for recipe in ("scan", "scan-fast"):
            started, cpu_started = time.perf_counter(), cpu_seconds()
            with StolenShare() as stolen:
                outfit = fit_scan(scan=scan, recipe=recipe, seed=args.seed)
            seconds = time.perf_counter() - started
            row[recipe] = {
                "seconds": seconds,
                "cpu_seconds": cpu_seconds() - cpu_started,
                "stage_seconds": {s["name"]: s["seconds"] for s in outfit.info["stages"]},
                "cpu_stolen_share": stolen.share,
                "body_error_mm": body_error_mm(outfit, arrays["body_vertices"]),
                "scan_to_garment_mm": {g.cls: g.metrics["scan_to_garment_mm"] for g in outfit.garments},
                "garment_to_scan_mm": {g.cls: g.metrics["garment_to_scan_mm"] for g in outfit.garments},
            }
            steal = "" if stolen.share is None else f" ({stolen.share:.0%} of the CPU taken by the host)"
            print(f"{row['name']} {recipe:9s} {seconds:5.1f} s{steal}, body {row[recipe]['body_error_mm']:.1f} mm, "
                  + ", ".join(f"{c} {d:.1f}" for c, d in row[recipe]["scan_to_garment_mm"].items()), flush=True)
        result["scans"].append(row)

    body_recipe = load_recipe("scan")
    body_recipe.stages = [s for s in body_recipe.stages if s.kind in ("placement", "body", "segment")]
    rng = np.random.default_rng(args.seed)
    for k in range(args.robust):
        folder = folders[k % len(folders)]
        scan = read_scan(os.path.join(folder, "scan.ply"))
        arrays, _, _ = read_truth(folder)
        yaw, upside_down = float(rng.uniform(0, 2 * np.pi)), bool(k % 2)
        moved, matrix = turned(scan, yaw, upside_down)
        outfit = fit_scan(scan=moved, recipe=body_recipe, garments=[], seed=args.seed)
        # Both are in the scan file's frame (the turned scan's file frame is the original one).
        error = body_error_mm(outfit, arrays["body_vertices"])
        result["robust"].append({"name": os.path.basename(folder), "yaw": yaw, "upside_down": upside_down,
                                 "body_error_mm": error, "success": error <= 40.0})
        print(f"robust {k}: yaw {np.degrees(yaw):5.0f} deg, upside down {upside_down}: body {error:.1f} mm", flush=True)

    for folder in folders[: args.segment]:
        scan = read_scan(os.path.join(folder, "scan.ply"))
        truth = scan.labels.copy()
        unlabelled = dataclasses.replace(scan, labels=None)
        outfit = fit_scan(scan=unlabelled, recipe="scan", seed=args.seed)
        accuracy = float(np.mean(outfit.labels == truth))
        result["segment"].append({"name": os.path.basename(folder), "accuracy": accuracy,
                                  "fitted": [g.cls for g in outfit.garments]})
        print(f"segment {os.path.basename(folder)}: {accuracy:.1%} of vertices labelled as in the truth", flush=True)

    # A part run with a count of 0 keeps that part of the previous result file (said so in the JSON), so the
    # three parts can be measured one at a time.
    previous_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "fit.json")
    if os.path.exists(previous_path):
        with open(previous_path) as handle:
            previous = json.load(handle)
        carried = [part for part in ("scans", "robust", "segment") if not result[part] and previous.get(part)]
        for part in carried:
            result[part] = previous[part]
        result["carried_over"] = carried
        # Which machine measured each carried part (its times hold for that machine only).
        result["part_machines"] = {part: previous.get("part_machines", {}).get(part, previous.get("machine"))
                                   for part in carried}
    summary = {}
    for recipe in ("scan", "scan-fast"):
        rows = [r[recipe] for r in result["scans"]]
        if not rows:
            continue
        per_class = {}
        for r in rows:
            for cls, d in r["scan_to_garment_mm"].items():
                per_class.setdefault(cls, []).append(d)
        summary[recipe] = {
            "seconds_median": float(np.median([r["seconds"] for r in rows])),
            "cpu_seconds_median": _median_or_none([r.get("cpu_seconds") for r in rows]),
            "cpu_stolen_share_median": _median_or_none([r.get("cpu_stolen_share") for r in rows]),
            "body_error_mm_median": float(np.median([r["body_error_mm"] for r in rows])),
            "scan_to_garment_mm_median": {c: float(np.median(v)) for c, v in per_class.items()},
        }
    if result["robust"]:
        summary["robust_success"] = float(np.mean([r["success"] for r in result["robust"]]))
    if result["segment"]:
        summary["segmentation_accuracy_median"] = float(np.median([r["accuracy"] for r in result["segment"]]))
    summary["targets"] = {"scan_seconds": 90, "scan_fast_seconds": 45, "scan_to_garment_mm": TARGET_MM,
                          "body_error_mm": 20, "robust_success": 0.95, "segmentation_accuracy": 0.85}
    result["summary"] = summary
    print(summary)
    write_result("fit", result)


if __name__ == "__main__":
    main()
