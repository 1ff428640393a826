"""Garment-model quality, the numbers we quote (JSON in bench/results/garment_model.json):

1. Reconstruction of held-out wardrobe garments (seeds never used in training) by optimising z only:
   mean two-way surface distance per class and type (targets: <= 5 mm upper, pants, skirt; <= 4 mm
   shoes; <= 8 mm hair), and the genus of the extracted shell against the source's boundary loops - 1.
2. Random codes as `smplicit-fit sample CLASS --random --seed S` draws them (`random_code`, seeds 1..N, at
   sample's 256^3 on the default body): how many give a valid garment, i.e. one of at least MIN_FACES faces
   with one main component and a plausible extent (target: all); and, with --baseline, the same seeds drawn
   as before (one unbounded Gaussian draw, no check).
3. Interpretability: correlation of the first PCA direction of z_cut with sleeve length (upper) and leg
   length (pants) over the held-out codes (target |r| >= 0.8); interpolation tshirt -> hoodie and
   tshirt -> jacket (contact sheet bench/results/interpolation.png, every step valid).
4. Re-targeting: one code on 5 very different bodies, share of garment vertices outside the body
   (target >= 98%).

Run: python bench/bench_garment_model.py [--per-type 4] [--random 100] [--resolution 256] [--iterations 200]
     [--classes ...] [--part all|random] [--baseline]
--part random measures part 2 alone and writes it into the JSON, keeping the other parts' recorded numbers.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch
import trimesh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import machine, write_result  # noqa: E402

from smplicit_fit import render  # noqa: E402
from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.errors import InputError  # noqa: E402
from smplicit_fit.garment_classes import CLASSES  # noqa: E402
from smplicit_fit.garments.generate import garment_mesh  # noqa: E402
from smplicit_fit.garments.model import TRUNCATION_SDS, load_garment_model  # noqa: E402
from smplicit_fit.garments.reconstruct import fit_code  # noqa: E402
from smplicit_fit.garments.sampling import RANDOM_CODE_TRIES, random_code  # noqa: E402
from smplicit_fit.geometry.distance import MeshDistance  # noqa: E402
from smplicit_fit.geometry.mesh_ops import shell_genus  # noqa: E402
from smplicit_fit.wardrobe import catalog, samples  # noqa: E402
from smplicit_fit.wardrobe.bodies import sample_shape  # noqa: E402
from smplicit_fit.wardrobe.body_context import BodyContext  # noqa: E402
from smplicit_fit.wardrobe.garment import EXPECTED_LOOPS  # noqa: E402

TARGET_MM = {"upper": 5.0, "pants": 5.0, "skirt": 5.0, "shoes": 4.0, "hair": 8.0}
HELD_OUT_SEED = 9000  # training data uses seeds 101-105
MIN_FACES = 5000  # a garment's shell at 256^3 has 12k (a pair of small shoes) to 300k faces
SAMPLE_RESOLUTION = 256  # `smplicit-fit sample`'s default
RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")


def two_way_distance(vertices, faces, source_vertices, source_faces, n=20000, seed=0):
    """Mean surface distance (m) source -> reconstruction and reconstruction -> source, area-sampled."""
    src = trimesh.sample.sample_surface(trimesh.Trimesh(source_vertices, source_faces, process=False), n, seed=seed)[0]
    rec = trimesh.sample.sample_surface(trimesh.Trimesh(vertices, faces, process=False), n, seed=seed)[0]
    to_rec = MeshDistance(vertices, faces).unsigned(src)
    to_src = MeshDistance(source_vertices, source_faces).unsigned(rec)
    return float(to_rec.mean()), float(to_src.mean())


def piece_count(vertices, faces) -> int:
    return len(trimesh.Trimesh(vertices, faces, process=False).split(only_watertight=False))


def plausible(model, body, shape, mesh) -> bool:
    """One main component (>= 90% of faces) spanning at least a fifth of the class's box on its longest axis."""
    if mesh is None or len(mesh.faces) == 0:
        return False
    faces = mesh.faces
    if model.cls == "shoes":  # a left shoe and its mirror image: judge the left one
        faces = faces[mesh.vertices[faces].mean(1)[:, 0] > 0]
        if len(faces) == 0:
            return False
    pieces = trimesh.Trimesh(mesh.vertices, faces, process=False).split(only_watertight=False)
    sizes = np.array([len(p.faces) for p in pieces])
    lo, hi = model.box(body, shape)
    main = pieces[int(sizes.argmax())]
    return sizes.max() >= 0.9 * sizes.sum() and np.ptp(main.vertices, axis=0).max() > 0.2 * (hi - lo).max()


def held_out(body, cls, per_type, rng_seed):
    """(BodyContext, garment, samples) of per_type garments of every type of the class, on new bodies."""
    out = []
    for t, entry in enumerate(catalog.CATALOG[cls]):
        for k in range(per_type):
            rng = np.random.default_rng([HELD_OUT_SEED, rng_seed, t, k])
            ctx = BodyContext(body, torch.as_tensor(sample_shape(body, rng), dtype=body.dtype)[None])
            garment = catalog.sample_garment(ctx, cls, rng, entry.name)
            # Sampled as the training data is: over the class's whole region and near the body, so that
            # the fit sees where this garment is not (a tank's bare arms) as well as where it is.
            points, distance = samples.distance_samples(garment, 30000, rng, box=catalog.region_box(ctx, cls),
                                                        body_vertices=ctx.vertices[garment.pose])
            out.append((ctx, garment, points, distance))
    return out


def reconstruction(model, body, cls, per_type, resolution, iterations):
    rows = []
    for ctx, garment, points, distance in held_out(body, cls, per_type, CLASSES.index(cls)):
        z = fit_code(model, body, ctx.shape, points, distance, iterations=iterations)
        mesh = garment_mesh(model, body, ctx.shape, torch.as_tensor(z), resolution=resolution)
        if cls == "shoes":  # the source is the left shoe; compare with the reconstruction's left half
            keep = mesh.vertices[mesh.faces].mean(1)[:, 0] > 0
            faces = mesh.faces[keep]
        else:
            faces = mesh.faces
        src_to_rec, rec_to_src = two_way_distance(mesh.vertices, faces, garment.vertices, garment.faces)
        pieces = piece_count(mesh.vertices, faces)
        expected = EXPECTED_LOOPS.get((cls, garment.type))
        genus = shell_genus(mesh.vertices, faces) if len(faces) else None
        rows.append({
            "type": garment.type,
            "params": garment.params,
            "z": z.tolist(),
            "source_to_reconstruction_mm": 1000 * src_to_rec,
            "reconstruction_to_source_mm": 1000 * rec_to_src,
            "two_way_mm": 500 * (src_to_rec + rec_to_src),
            "pieces": pieces,
            "genus": genus,
            "expected_genus": expected - 1 if expected else None,
        })
        print(f"  {cls}/{garment.type}: two-way {rows[-1]['two_way_mm']:.2f} mm, genus {genus} "
              f"(expected {rows[-1]['expected_genus']})", flush=True)
    return rows


def summarise(rows, cls):
    by_type = {}
    for row in rows:
        by_type.setdefault(row["type"], []).append(row)
    summary = {
        "mean_two_way_mm": float(np.mean([r["two_way_mm"] for r in rows])),
        "target_mm": TARGET_MM[cls],
        "per_type_mm": {t: float(np.mean([r["two_way_mm"] for r in rs])) for t, rs in by_type.items()},
        "genus_match": float(np.mean([r["genus"] == r["expected_genus"]
                                      for r in rows if r["expected_genus"] is not None] or [np.nan])),
    }
    return summary


def correlation(model, rows, key):
    cut = np.array([r["z"][: model.cut_dim] for r in rows])
    values = np.array([r["params"][key] for r in rows])
    projection = (cut - model.latent.mean[: model.cut_dim]) @ model.latent.cut_components[0]
    return float(np.corrcoef(projection, values)[0, 1])


def random_codes(model, body, count, resolution=SAMPLE_RESOLUTION, baseline=False):
    """Seeds 1..count drawn as `sample --random --seed S` draws them, each garment extracted at `resolution`:
    valid ones (`plausible`, >= MIN_FACES faces), the seeds that needed more than one draw, the faces; with
    `baseline`, the same seeds drawn the old way (one unbounded draw, `truncation=None`), for comparison."""
    started = time.perf_counter()
    shape = body.default_shape()
    rows = []
    for seed in range(1, count + 1):
        try:
            z = random_code(model, body, shape, np.random.default_rng(seed), resolution=resolution)
        except InputError:
            rows.append({"seed": seed, "draws": None, "faces": 0, "valid": False})
            continue
        again = np.random.default_rng(seed)  # which draw it was: the same generator, draw by draw
        draws = next(k for k in range(1, RANDOM_CODE_TRIES + 1) if np.array_equal(model.latent.sample(again)[0], z))
        rows.append({"seed": seed, "draws": draws, **garment_validity(model, body, shape, z, resolution)})
    result = validity_summary(rows)
    result.update({"sampler": f"random_code: truncated at {TRUNCATION_SDS:g} sd, up to {RANDOM_CODE_TRIES} draws",
                   "seeds": [1, count], "resolution": resolution, "min_faces": MIN_FACES,
                   "redrawn_seeds": [r["seed"] for r in rows if (r["draws"] or 0) > 1]})
    if baseline:
        old = [{"seed": seed, **garment_validity(
            model, body, shape, model.latent.sample(np.random.default_rng(seed), truncation=None)[0], resolution)}
            for seed in range(1, count + 1)]
        result["unbounded_single_draw"] = validity_summary(old)
    result["seconds"] = time.perf_counter() - started
    result["machine"] = machine()
    return result


def garment_validity(model, body, shape, z, resolution):
    mesh = garment_mesh(model, body, shape, torch.as_tensor(z), resolution=resolution)
    faces = int(len(mesh.faces))
    return {"faces": faces, "valid": bool(faces >= MIN_FACES and plausible(model, body, shape, mesh))}


def validity_summary(rows):
    faces = [r["faces"] for r in rows if r["faces"]]
    return {"valid": sum(r["valid"] for r in rows), "count": len(rows),
            "empty_seeds": [r["seed"] for r in rows if r["faces"] == 0],
            "invalid_seeds": [r["seed"] for r in rows if not r["valid"]],
            "faces_min": min(faces) if faces else 0, "faces_median": float(np.median(faces)) if faces else 0.0}


def interpolation_sheet(model, body, resolution, path):
    shape = body.default_shape()
    with torch.no_grad():
        skin = body.canonical(shape, model.pose_kind)[0].numpy()
    tiles, captions, valid = [], [], []
    for end in ("hoodie", "jacket"):
        a, b = model.latent.prototypes["tshirt"], model.latent.prototypes[end]
        for t in np.linspace(0, 1, 6):
            mesh = garment_mesh(model, body, shape, torch.as_tensor((1 - t) * a + t * b), resolution=resolution)
            valid.append(plausible(model, body, shape, mesh))
            drawables = [render.Drawable(skin, body.faces, color=render.PALETTE["skin"]),
                         render.Drawable(mesh.vertices, mesh.faces, color=render.PALETTE["upper"])]
            tiles.append(render.render(drawables, "front", 220))
            captions.append(f"tshirt->{end} {t:.1f}")
    render.save_png(path, render.contact_sheet(tiles, 6, captions, tile_height=220))
    return float(np.mean(valid))


def retargeting(model, body, z, resolution):
    shapes = [
        {"gender": 0.0, "weight": 0.05, "muscle": 0.2, "height": 0.6},
        {"gender": 1.0, "weight": 0.95, "height": 0.25},
        {"gender": 0.0, "muscle": 0.9, "weight": 0.6, "height": 0.5},
        {"gender": 1.0, "weight": 0.1, "height": 0.2, "age": 0.95},
        {"gender": 0.5, "weight": 0.8, "proportions": 0.9, "height": 0.45},
    ]
    shares = []
    for values in shapes:
        shape = body.shape_from_dict(values)
        mesh = garment_mesh(model, body, shape, torch.as_tensor(z), resolution=resolution)
        with torch.no_grad():
            vertices = body.canonical(shape, model.pose_kind)[0].numpy()
        inside = MeshDistance(vertices, body.faces).inside(mesh.vertices)
        shares.append(float(1 - inside.mean()))
    return shares


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--per-type", type=int, default=4)
    parser.add_argument("--random", type=int, default=100, help="random codes: seeds 1..N")
    parser.add_argument("--resolution", type=int, default=256)
    parser.add_argument("--iterations", type=int, default=200, help="z-only optimisation steps per garment")
    parser.add_argument("--classes", default="upper,pants,skirt,shoes,hair")
    parser.add_argument("--part", choices=("all", "random"), default="all",
                        help="random: only the random codes, written into the earlier results")
    parser.add_argument("--baseline", action="store_true",
                        help="random codes also drawn as before (unbounded, one draw), for comparison")
    args = parser.parse_args()
    torch.set_num_threads(2)
    body = load_body_model()
    if args.part == "random":
        write_result("garment_model", merge_random_part(random_part(body, args)))
        return
    result = {"per_type": args.per_type, "resolution": args.resolution, "random": args.random,
              "iterations": args.iterations, "classes": {}}
    for cls in args.classes.split(","):
        started = time.perf_counter()
        model = load_garment_model(cls)
        print(f"{cls}: reconstructing held-out garments", flush=True)
        rows = reconstruction(model, body, cls, args.per_type, args.resolution, args.iterations)
        entry = {"reconstruction": summarise(rows, cls), "rows": rows}
        print(f"{cls}: random codes", flush=True)
        entry["random_codes"] = random_codes(model, body, args.random, baseline=args.baseline)
        entry["random_valid"] = entry["random_codes"]["valid"] / entry["random_codes"]["count"]
        if cls == "upper":
            entry["pc1_sleeve_r"] = correlation(model, rows, "sleeve")
            entry["interpolation_valid"] = interpolation_sheet(model, body, min(args.resolution, 192),
                                                               os.path.join(RESULTS, "interpolation.png"))
            entry["retargeting_outside"] = retargeting(model, body, model.latent.prototypes["tshirt"],
                                                       min(args.resolution, 192))
        if cls == "pants":
            entry["pc1_length_r"] = correlation(model, rows, "length")
        entry["seconds"] = time.perf_counter() - started
        entry["settings"] = {k: result[k] for k in ("per_type", "resolution", "random", "iterations")}
        entry["machine"] = machine()
        result["classes"][cls] = entry
        s = entry["reconstruction"]
        print(f"{cls}: two-way {s['mean_two_way_mm']:.2f} mm (target {s['target_mm']}), "
              f"genus match {s['genus_match']:.0%}, random valid {entry['random_valid']:.0%}", flush=True)
    write_result("garment_model", merge_earlier(result))


def random_part(body, args):
    """class -> `random_codes` of each class asked for."""
    part = {}
    for cls in args.classes.split(","):
        print(f"{cls}: random codes", flush=True)
        part[cls] = random_codes(load_garment_model(cls), body, args.random, baseline=args.baseline)
        r = part[cls]
        before = (f" (before: {r['unbounded_single_draw']['valid']}, invalid seeds "
                  f"{r['unbounded_single_draw']['invalid_seeds']})" if "unbounded_single_draw" in r else "")
        print(f"{cls}: {r['valid']} of {r['count']} valid, redrawn {r['redrawn_seeds']}{before}", flush=True)
    return part


def merge_random_part(part):
    """The earlier results with each measured class's random codes (and its random_valid) replaced."""
    earlier = earlier_results()
    for cls, random in part.items():
        entry = earlier["classes"].setdefault(cls, {})
        entry["random_codes"] = random
        entry["random_valid"] = random["valid"] / random["count"]
    return {k: v for k, v in earlier.items() if k not in ("benchmark", "machine")}  # write_result adds them


def merge_earlier(result):
    """Classes measured by an earlier run are kept (each with its own settings), so classes can be run one at a time."""
    result["classes"] = {**earlier_results()["classes"], **result["classes"]}
    return result


def earlier_results():
    """The recorded results, each class holding the settings and machine of the run that measured it."""
    path = os.path.join(RESULTS, "garment_model.json")
    if not os.path.isfile(path):
        return {"classes": {}}
    with open(path) as handle:
        earlier = json.load(handle)
    for entry in earlier.setdefault("classes", {}).values():
        entry.setdefault("settings", {k: earlier.get(k) for k in ("per_type", "resolution", "random", "iterations")})
        entry.setdefault("machine", earlier.get("machine"))
    return earlier


if __name__ == "__main__":
    main()
