"""Many scans: `smplicit-fit batch --jobs 2` against one `smplicit-fit SCAN --out` process per scan, side by side
in one run, on the same wardrobe scans (JSON in bench/results/batch.json).

Both write the same outfit folders (checked byte for byte on the fitted meshes). The separate processes run one
after another, as a shell loop would, each paying its start (imports, body model, garment networks) and using
both cores where a fit forks; the batch starts two workers once and fits one scan on each core.
Target: the batch's throughput (scans an hour) >= 1.8 times that of the separate processes on 24 scans.

Run: python bench/bench_batch.py [--scans 24] [--recipe scan] [--jobs 2] [--data SCANS] [--keep DIR]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import StolenShare, write_result  # noqa: E402

from smplicit_fit.bench.run import make_data  # noqa: E402

COMPARED = ("body.ply", "upper.ply", "pants.ply", "skirt.ply", "shoes.ply", "hair.ply")
CLI = [sys.executable, "-m", "smplicit_fit.cli.main"]


def _same_meshes(a: str, b: str) -> bool:
    """Whether two outfit folders hold the same fitted meshes, byte for byte."""
    for name in COMPARED:
        paths = [os.path.join(folder, name) for folder in (a, b)]
        exists = [os.path.exists(p) for p in paths]
        if exists[0] != exists[1]:
            return False
        if exists[0] and open(paths[0], "rb").read() != open(paths[1], "rb").read():
            return False
    return True


def _run(command: list) -> float:
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scans", type=int, default=24)
    parser.add_argument("--recipe", default="scan")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", help="a folder of wardrobe scan folders (scan_000/...) instead of making them")
    parser.add_argument("--keep", help="write the outfits here instead of a temporary folder")
    args = parser.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="bench-batch-")
    if args.data:
        folders = sorted(os.path.join(args.data, n) for n in os.listdir(args.data) if n.startswith("scan_"))
    else:
        folders = make_data(os.path.join(work, "scans"), args.scans, seed=1000 + args.seed, jobs=2)
    folders = folders[: args.scans]
    # The batch names each outfit after its scan's folder (scan_000-scan, ...) since every file is scan.ply.
    scans = [os.path.join(folder, "scan.ply") for folder in folders]

    separate_root = os.path.join(work, "separate")
    shutil.rmtree(separate_root, ignore_errors=True)
    separate = []
    with StolenShare() as stolen_separate:
        for folder, scan in zip(folders, scans):
            out = os.path.join(separate_root, os.path.basename(folder))
            separate.append(_run([*CLI, scan, "--out", out, "--recipe", args.recipe, "--seed", str(args.seed),
                                  "--quiet"]))
            print(f"separate {os.path.basename(folder)}: {separate[-1]:.1f} s", flush=True)
    batch_out = os.path.join(work, "batch")
    shutil.rmtree(batch_out, ignore_errors=True)
    with StolenShare() as stolen_batch:
        batch_seconds = _run([*CLI, "batch", *scans, "--out", batch_out, "--jobs", str(args.jobs), "--recipe",
                              args.recipe, "--seed", str(args.seed), "--quiet"])
    print(f"batch --jobs {args.jobs}: {batch_seconds:.1f} s", flush=True)

    with open(os.path.join(batch_out, "summary.json")) as handle:
        rows = {row["input"]: row for row in json.load(handle)["inputs"]}
    same = [_same_meshes(os.path.join(separate_root, os.path.basename(folder)),
                         os.path.join(batch_out, rows[os.path.abspath(scan)]["name"]))
            for folder, scan in zip(folders, scans)]
    fits_in_worker = [float(r["seconds"]) for r in rows.values() if r["status"] == "done"]
    fit_only = []
    for row in rows.values():
        with open(os.path.join(batch_out, row["name"], "outfit.json")) as handle:
            fit_only.append(json.load(handle)["seconds"])
    separate_total = sum(separate)
    ratio = separate_total / batch_seconds
    result = {
        "scans": len(scans), "recipe": args.recipe, "jobs": args.jobs,
        "data": os.path.abspath(args.data) if args.data else f"made, seed {1000 + args.seed}",
        "separate": {"total_s": separate_total, "median_s": statistics.median(separate),
                     "scans_per_hour": 3600 * len(scans) / separate_total, "cpu_stolen_share": stolen_separate.share},
        "batch": {"total_s": batch_seconds, "scans_per_hour": 3600 * len(scans) / batch_seconds,
                  "median_input_s": statistics.median(fits_in_worker), "median_fit_s": statistics.median(fit_only),
                  "cpu_stolen_share": stolen_batch.share,
                  "done": sum(r["status"] == "done" for r in rows.values())},
        "throughput_ratio": ratio, "target_ratio": 1.8,
        "same_outfits": sum(same),
    }
    print(f"{len(scans)} scans, recipe {args.recipe}: separate {separate_total:.0f} s, batch --jobs {args.jobs} "
          f"{batch_seconds:.0f} s: {ratio:.2f}x the throughput (target 1.8x); same meshes in {sum(same)} of "
          f"{len(same)}; median per input in a worker {statistics.median(fits_in_worker):.1f} s "
          f"(fit {statistics.median(fit_only):.1f} s)")
    write_result("batch", result)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
