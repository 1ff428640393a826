"""Scans without labels: the segmentation and the fit it leads to, on held-out wardrobe scans (JSON in
bench/results/segment.json).

The scans are made as the segmentation's training scans are (colours, noise, holes, gaps under the arms and
between the legs, missing soles, supports, now and then a bare torso or bare legs) but from a seed training
never used, and at the benchmark's full size (50k vertices, Poisson depth 9). Each is fitted three times with
the default recipe: with its labels, without labels but with its colours, and without either (and, for
comparison, without either by the segment stages' rules, `method = "rules"`). Reported:
1. vertex accuracy of the fit's labels (labels.npy) against the truth, colour and colourless: median and worst
   (targets: colourless median >= 97 % and worst >= 93 %; coloured median >= 98 %), and per-class IoU over
   all scans' vertices (targets >= 0.9 upper, pants, skirt, hair; >= 0.85 shoes);
2. per class, the scan -> garment error of the unlabelled fits against the labelled fit of the same scan
   (target: within 1.3x or +1 mm, whichever is larger), and garments fitted that the scan does not wear
   (target: on at most 1 scan in 20);
3. the seconds the segment stages add to a fit (target <= 3 s), against the fit's total.
Run: python bench/bench_segment.py [--scans 16] [--seed 0] [--jobs 2] [--recipe scan]
"""
import argparse
import dataclasses
import os
import sys
import tempfile
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.config import from_dict, read_toml  # noqa: E402
from smplicit_fit.fitting.recipe import load_recipe  # noqa: E402
from smplicit_fit.garment_classes import CLASSES, IGNORE_LABEL, LABELS  # noqa: E402
from smplicit_fit.resources import recipe_path  # noqa: E402
from smplicit_fit.scans import read_scan  # noqa: E402
from smplicit_fit.segmentation.data import SegmentData, scan_options  # noqa: E402
from smplicit_fit.wardrobe import scans as wardrobe_scans  # noqa: E402
from smplicit_fit.wardrobe.dataset import parallel_map  # noqa: E402
from smplicit_fit.wardrobe.scan_folder import write_scan_folder  # noqa: E402

HELD_OUT_SEED = 7301  # never a training seed (train-segment.toml's is 301)
VERSIONS = ("labelled", "colour", "colourless", "colourless-rules")  # the last: the segment stages' rules
SEGMENT_KINDS = ("segment",)


def bench_data() -> SegmentData:
    """The training data's settings at the benchmark's full scan size, from a held-out seed."""
    data = from_dict(SegmentData, read_toml(recipe_path("train-segment.toml"))["data"])
    return dataclasses.replace(data, seed=HELD_OUT_SEED, vertices=50000, poisson_depth=9)


def _make(task):
    data, folder, k = task
    torch.set_num_threads(1)
    body = load_body_model("anny")
    rng = np.random.default_rng([data.seed, k])
    made = wardrobe_scans.make_scan(body, rng, scan_options(data, rng))
    path = os.path.join(folder, f"scan_{k:03d}")
    write_scan_folder(path, made, body.name, seed=[data.seed, k])
    return path


def _fit(task):
    from smplicit_fit.fitting.fit import fit_scan

    path, version, recipe = task
    torch.set_num_threads(1)
    scan = read_scan(os.path.join(path, "scan.ply"))
    truth = scan.labels
    if version != "labelled":
        scan = dataclasses.replace(scan, labels=None, colors=scan.colors if version == "colour" else None)
    recipe = load_recipe(recipe)
    if version.endswith("-rules"):
        for stage in recipe.stages:
            if stage.kind == "segment":
                stage.method = "rules"
    started = time.perf_counter()
    outfit = fit_scan(scan=scan, recipe=recipe, seed=0)
    seconds = time.perf_counter() - started
    worn = sorted({cls for cls in CLASSES if np.sum(truth == LABELS[cls]) >= 200})
    return {"name": os.path.basename(path), "version": version, "seconds": seconds,
            "segment_seconds": sum(s["seconds"] for s in outfit.info["stages"] if s["kind"] in SEGMENT_KINDS),
            "labels": outfit.labels.astype(np.uint8), "truth": truth.astype(np.uint8), "worn": worn,
            "fitted": sorted(g.cls for g in outfit.garments),
            "scan_to_garment_mm": {g.cls: g.metrics["scan_to_garment_mm"] for g in outfit.garments}}


def iou(rows, label: int):
    inter = union = 0
    for row in rows:
        known = row["truth"] != IGNORE_LABEL
        a, b = row["labels"][known] == label, row["truth"][known] == label
        inter += int(np.sum(a & b))
        union += int(np.sum(a | b))
    return inter / union if union else None


def accuracy(row) -> float:
    known = row["truth"] != IGNORE_LABEL
    return float(np.mean(row["labels"][known] == row["truth"][known]))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scans", type=int, default=16)
    parser.add_argument("--seed", type=int, default=0, help="added to the held-out seed")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--recipe", default="scan")
    parser.add_argument("--data", help="a folder of scans this script made before (scan_000, ...)")
    args = parser.parse_args()
    data = dataclasses.replace(bench_data(), seed=HELD_OUT_SEED + args.seed)
    folder = args.data or os.path.join(tempfile.mkdtemp(prefix="bench-segment-"), "scans")
    os.makedirs(folder, exist_ok=True)
    missing = [(data, folder, k) for k in range(args.scans)
               if not os.path.isfile(os.path.join(folder, f"scan_{k:03d}", "outfit.json"))]
    for path in parallel_map(_make, missing, args.jobs):
        print(f"made {path}", flush=True)
    paths = [os.path.join(folder, f"scan_{k:03d}") for k in range(args.scans)]
    rows = {}
    for row in parallel_map(_fit, [(p, v, args.recipe) for p in paths for v in VERSIONS], args.jobs):
        rows[(row["name"], row["version"])] = row
        extra = sorted(set(row["fitted"]) - set(row["worn"]))
        print(f"{row['name']} {row['version']:10s} {row['seconds']:5.1f} s, labels {accuracy(row):.1%}"
              + (f", extra {extra}" if extra else "") + ", " +
              ", ".join(f"{c} {d:.1f}" for c, d in row["scan_to_garment_mm"].items()), flush=True)
    names = [os.path.basename(p) for p in paths]
    result = {"data": {"seed": data.seed, "scans": args.scans, "vertices": data.vertices},
              "recipe": args.recipe, "scans": []}
    for name in names:
        labelled = rows[(name, "labelled")]
        entry = {"name": name, "worn": labelled["worn"], "labelled": {
            "seconds": labelled["seconds"], "scan_to_garment_mm": labelled["scan_to_garment_mm"]}}
        for version in VERSIONS[1:]:
            row = rows[(name, version)]
            entry[version] = {"accuracy": accuracy(row), "seconds": row["seconds"],
                              "segment_seconds": row["segment_seconds"], "fitted": row["fitted"],
                              "extra": sorted(set(row["fitted"]) - set(row["worn"])),
                              "missed": sorted(set(labelled["fitted"]) - set(row["fitted"])),
                              "scan_to_garment_mm": row["scan_to_garment_mm"]}
        result["scans"].append(entry)
    summary = {}
    for version in VERSIONS[1:]:
        chosen = [rows[(n, version)] for n in names]
        scores = [accuracy(r) for r in chosen]
        summary[version] = {
            "accuracy_median": float(np.median(scores)), "accuracy_worst": float(np.min(scores)),
            "iou": {name: iou(chosen, label) for name, label in LABELS.items()},
            "scans_with_extra_garment": sum(bool(e[version]["extra"]) for e in result["scans"]),
            "segment_seconds_median": float(np.median([r["segment_seconds"] for r in chosen])),
            "seconds_median": float(np.median([r["seconds"] for r in chosen])),
            "error_ratio": {}}
        for cls in CLASSES:
            pairs = [(e["labelled"]["scan_to_garment_mm"][cls], e[version]["scan_to_garment_mm"].get(cls))
                     for e in result["scans"] if cls in e["labelled"]["scan_to_garment_mm"]]
            if not pairs:
                continue
            fitted = [(a, b) for a, b in pairs if b is not None]
            within = [b <= max(1.3 * a, a + 1.0) for a, b in fitted]
            summary[version]["error_ratio"][cls] = {
                "labelled_mm_median": float(np.median([a for a, _ in pairs])),
                "unlabelled_mm_median": float(np.median([b for _, b in fitted])) if fitted else None,
                "ratio_median": float(np.median([b / a for a, b in fitted])) if fitted else None,
                "within_target": int(sum(within)), "scans": len(pairs), "missed": len(pairs) - len(fitted)}
    summary["labelled_seconds_median"] = float(np.median([rows[(n, "labelled")]["seconds"] for n in names]))
    result["summary"] = summary
    result["targets"] = {"accuracy_colourless_median": 0.97, "accuracy_colourless_worst": 0.93,
                         "accuracy_colour_median": 0.98, "iou": {"upper": 0.9, "pants": 0.9, "skirt": 0.9,
                                                                 "hair": 0.9, "shoes": 0.85},
                         "error_ratio": 1.3, "error_margin_mm": 1.0, "extra_garment_share": 0.05,
                         "segment_seconds": 3.0}
    for version in VERSIONS[1:]:
        s = summary[version]
        print(f"{version}: accuracy median {s['accuracy_median']:.1%}, worst {s['accuracy_worst']:.1%}; IoU "
              + ", ".join(f"{c} {v:.2f}" for c, v in s["iou"].items() if v is not None)
              + f"; extra garment on {s['scans_with_extra_garment']} of {len(names)}; segment stages "
              f"{s['segment_seconds_median']:.1f} s of {s['seconds_median']:.1f} s")
        for cls, e in s["error_ratio"].items():
            unlabelled = "-" if e["unlabelled_mm_median"] is None else f"{e['unlabelled_mm_median']:.1f}"
            print(f"  {cls}: labelled {e['labelled_mm_median']:.1f} mm, unlabelled {unlabelled} mm; within target "
                  f"on {e['within_target']} of {e['scans']} ({e['missed']} missed)")
    write_result("segment", result)


if __name__ == "__main__":
    main()
