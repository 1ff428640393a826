"""Wardrobe throughput: garments per second with 50k distance samples each, all classes, 2 processes.

Target (2 cores): >= 2 garments/s. Also times labelled-scan synthesis (not targeted).
Run: python bench/bench_wardrobe.py [--n 60] [--jobs 2] [--scans 2]
"""
import argparse
import os
import shutil
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.wardrobe import catalog, dataset, scans  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--n", type=int, default=60)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--per-body", type=int, default=8)
    parser.add_argument("--scans", type=int, default=2)
    args = parser.parse_args()
    classes = list(catalog.CATALOG)
    out = tempfile.mkdtemp(prefix="bench-wardrobe-")
    try:
        # A short warm-up run starts the worker interpreters' disk caches; the timed run starts fresh workers.
        dataset.generate_garments(os.path.join(out, "warm"), 2, classes[:1], seed=99, jobs=1, garments_per_body=2)
        start = time.perf_counter()
        entries = dataset.generate_garments(
            os.path.join(out, "run"), args.n, classes, seed=0, jobs=args.jobs, garments_per_body=args.per_body
        )
        elapsed = time.perf_counter() - start
        per_class = {c: sum(e["class"] == c for e in entries) for c in classes}
        retries = sum(bool(e["notes"]) for e in entries)
        body = load_body_model()
        scan_times = []
        for k in range(args.scans):
            t = time.perf_counter()
            scans.make_scan(body, np.random.default_rng([0, 2, k]))
            scan_times.append(time.perf_counter() - t)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    result = {
        "garments": args.n,
        "jobs": args.jobs,
        "garments_per_body": args.per_body,
        "points_per_garment": dataset.SAMPLE_POINTS,
        "wall_s": elapsed,
        "garments_per_s": args.n / elapsed,
        "per_class": per_class,
        "garments_redrawn": retries,
        "scan_s_median": float(np.median(scan_times)) if scan_times else None,
        "target_garments_per_s": 2.0,
    }
    print(f"{args.n} garments in {elapsed:.1f} s with {args.jobs} processes: "
          f"{args.n / elapsed:.2f} garments/s (target 2)")
    if scan_times:
        print(f"labelled scan (50k vertices): median {np.median(scan_times):.1f} s")
    write_result("wardrobe", result)


if __name__ == "__main__":
    main()
