"""Mesh-extraction speed: one garment at 256^3 effective resolution, coarse-to-fine against the dense grid.

Target (2 cores): <= 2 s per garment at 256^3. The extraction runs as `garment_mesh` runs it
(`extraction_settings`: the shell's level, the clip, the children's test), without the shell's tightening.
The same extraction without the children's test is timed beside it, and the dense grid once, as baselines.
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
from common import StolenShare, write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.garments.extract import dense_extract, extract_mesh  # noqa: E402
from smplicit_fit.garments.generate import extraction_settings, udf_function  # noqa: E402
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
        settings = extraction_settings(model, lo, hi, args.resolution)
        variants = {"with": settings, "without": {**settings, "child_lipschitz": None}}
        times = {variant: [] for variant in variants}
        meshes = {}
        with StolenShare() as stolen:
            for _ in range(args.repeats):
                for variant, keywords in variants.items():  # interleaved: the host's load falls on both alike
                    start = time.perf_counter()
                    with parametrize.cached():  # as garment_mesh evaluates: weight-normalised weights computed once
                        meshes[variant] = extract_mesh(field, lo, hi, **keywords)
                    times[variant].append(time.perf_counter() - start)
        mesh = meshes["with"]
        entry = {"prototype": name, "median_s": float(np.median(times["with"])), "evaluations": mesh.evaluations,
                 "faces": int(len(mesh.faces)), "voxel_mm": 1000 * mesh.voxel, "level_mm": 1000 * settings["threshold"],
                 "clip_mm": 1000 * settings["clip"], "child_lipschitz": settings["child_lipschitz"],
                 "stolen_share": stolen.share,
                 "without_child_test_s": float(np.median(times["without"])),
                 "without_child_test_evaluations": meshes["without"].evaluations,
                 "same_mesh_without_child_test": bool(
                     np.array_equal(mesh.faces, meshes["without"].faces)
                     and np.allclose(mesh.vertices, meshes["without"].vertices, atol=1e-6))}
        if not args.no_dense and cls == args.classes.split(",")[0]:
            start = time.perf_counter()
            with parametrize.cached():
                dense = dense_extract(field, lo, hi, settings["threshold"], resolution=args.resolution)
            entry["dense_s"] = time.perf_counter() - start
            entry["dense_evaluations"] = dense.evaluations
            entry["speedup"] = entry["dense_s"] / entry["median_s"]
        result["classes"][cls] = entry
        extra = f", dense {entry['dense_s']:.1f} s ({entry['speedup']:.0f}x)" if "dense_s" in entry else ""
        print(f"{cls:6s} {name:10s} coarse-to-fine {entry['median_s']:.2f} s, {mesh.evaluations} evaluations "
              f"(without the children's test {entry['without_child_test_s']:.2f} s, "
              f"{entry['without_child_test_evaluations']}; same mesh: {entry['same_mesh_without_child_test']}), "
              f"voxel {entry['voxel_mm']:.1f} mm{extra}, host took {100 * (stolen.share or 0):.0f} % of the CPU",
              flush=True)
    result["target_s"] = 2.0
    write_result("extract", result)


if __name__ == "__main__":
    main()
