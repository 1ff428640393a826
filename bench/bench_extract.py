"""Mesh-extraction speed: one garment at 256^3 effective resolution, coarse-to-fine against the dense grid.

Target (2 cores): <= 2 s per garment at 256^3. The dense-grid time is measured once as the baseline ratio.
Run: python bench/bench_extract.py [--classes upper,pants] [--repeats 3] [--no-dense]
"""
import argparse
import os
import sys
import time

import numpy as np
import torch
from torch.nn.utils import parametrize

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.garments.extract import dense_extract, extract_mesh  # noqa: E402
from smplicit_fit.garments.generate import udf_function  # noqa: E402
from smplicit_fit.garments.model import load_garment_model  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--classes", default="upper,pants,skirt,shoes,hair")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--resolution", type=int, default=256)
    parser.add_argument("--no-dense", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(2)
    body = load_body_model()
    shape = body.default_shape()
    result = {"resolution": args.resolution, "classes": {}}
    for cls in args.classes.split(","):
        model = load_garment_model(cls)
        name = "tshirt" if cls == "upper" else sorted(model.latent.prototypes)[0]
        z = torch.as_tensor(model.latent.prototypes[name])
        lo, hi = model.box(body, shape)
        field = udf_function(model, body, shape, z)
        times, evaluations = [], 0
        for _ in range(args.repeats):
            start = time.perf_counter()
            with parametrize.cached():  # as garment_mesh evaluates: weight-normalised weights computed once
                mesh = extract_mesh(field, lo, hi, model.threshold, resolution=args.resolution)
            times.append(time.perf_counter() - start)
            evaluations = mesh.evaluations
        entry = {"prototype": name, "median_s": float(np.median(times)), "evaluations": evaluations, "faces": int(len(mesh.faces)),
                 "voxel_mm": 1000 * mesh.voxel}
        if not args.no_dense and cls == args.classes.split(",")[0]:
            start = time.perf_counter()
            with parametrize.cached():
                dense = dense_extract(field, lo, hi, model.threshold, resolution=args.resolution)
            entry["dense_s"] = time.perf_counter() - start
            entry["dense_evaluations"] = dense.evaluations
            entry["speedup"] = entry["dense_s"] / entry["median_s"]
        result["classes"][cls] = entry
        extra = f", dense {entry['dense_s']:.1f} s ({entry['speedup']:.0f}x)" if "dense_s" in entry else ""
        print(f"{cls:6s} {name:10s} coarse-to-fine {entry['median_s']:.2f} s, {evaluations} evaluations, "
              f"voxel {entry['voxel_mm']:.1f} mm{extra}", flush=True)
    result["target_s"] = 2.0
    write_result("extract", result)


if __name__ == "__main__":
    main()
