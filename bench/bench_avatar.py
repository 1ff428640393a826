"""The rigged avatar, repose and edit on fitted wardrobe scans and the shipped example (JSON in
bench/results/avatar.json).

Per scan (fitted with the scan-fast recipe, then written as an outfit folder as the commands write it):
1. gltf-validator on avatar.glb of the fit, of its re-poses (t-pose, walk) and of an edit: errors and warnings
   (target 0 and 0).
2. repose to t-pose and walk: share of garment vertices more than 3 mm inside the body (target <= 2%), from
   the skinning alone and after the push-out that repose applies.
3. repose to the fitted pose, and an edit that sets one code value to the value it has: largest vertex change
   (target <= 0.1 mm); and each garment extracted again from its code as an edit would (the fit's layering
   moves are not in it).
4. Blender's import of the fit's avatar (where Blender is installed): armature, weights summing to 1.

Run: python bench/bench_avatar.py [--scans 6] [--seed 0] [--data SCANS]
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import write_result  # noqa: E402

from smplicit_fit.avatar import consumers  # noqa: E402
from smplicit_fit.bench.run import make_data  # noqa: E402
from smplicit_fit.editing.edit import extract_again, parse_edits  # noqa: E402
from smplicit_fit.editing.repose import inside_share  # noqa: E402
from smplicit_fit.fitting.fit import fit_scan  # noqa: E402
from smplicit_fit.outfit import Outfit  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POSES = ("t-pose", "walk")


def largest_change_mm(a: Outfit, b: Outfit) -> float:
    """Largest vertex distance (mm: scans here are in metres) between two outfits with the same garments."""
    gaps = [np.abs(a.body_vertices - b.body_vertices).max()]
    gaps += [np.abs(x.vertices - y.vertices).max() for x, y in zip(a.garments, b.garments)]
    return 1000.0 * float(max(gaps))


def pooled_inside(outfit: Outfit) -> float:
    """Share of all garment vertices more than 3 mm inside the body."""
    shares = inside_share(outfit, depth=0.003)
    counts = {g.cls: len(g.vertices) for g in outfit.garments}
    return float(sum(shares[c] * counts[c] for c in shares) / max(1, sum(counts.values())))


def validate(folder: str) -> dict:
    with open(os.path.join(folder, "avatar.glb"), "rb") as handle:
        report = consumers.validate_glb(handle.read())
    return {"errors": report["numErrors"], "warnings": report["numWarnings"]}


def saved(outfit: Outfit, folder: str) -> str:
    os.makedirs(folder)
    outfit.save(folder)
    return folder


def measure(name: str, outfit: Outfit, work: str, can_validate: bool, can_blend: bool) -> dict:
    row = {"name": name, "garments": [g.cls for g in outfit.garments]}
    started = time.perf_counter()
    fit_folder = saved(outfit, os.path.join(work, name, "fit"))
    row["save_seconds"] = time.perf_counter() - started
    folders = {"fit": fit_folder}
    row["repose"] = {}
    for pose in POSES:
        skinned = outfit.repose(pose, push=False)
        reposed = outfit.repose(pose)
        row["repose"][pose] = {"inside_share_skinning": pooled_inside(skinned), "inside_share": pooled_inside(reposed),
                               "inside_share_by_class": inside_share(reposed, depth=0.003)}
        folders[pose] = saved(reposed, os.path.join(work, name, pose))
    row["repose_fitted_mm"] = largest_change_mm(outfit.repose(torch.as_tensor([outfit.pose])), outfit)
    garment = outfit.garments[0]
    same = outfit.edit(parse_edits(z=[f"{garment.cls}[0]={garment.z[0]!r}"]))
    row["edit_unchanged_mm"] = largest_change_mm(same, outfit)
    # What an edit extracts for a garment it changes, on the garment's own code: the fitted one, but for the
    # vertices the fit's layering lowered under another garment (counted apart).
    layered = " ".join(row_note for row_note in outfit.info.get("notes", []) if "lowered under" in row_note)
    row["extract_again_mm"] = {}
    for g in outfit.garments:
        again = extract_again(outfit, g)
        same_mesh = len(again.vertices) == len(g.vertices) and np.array_equal(again.faces, g.faces)
        gap = np.linalg.norm(again.vertices - g.vertices, axis=1) if same_mesh else None
        row["extract_again_mm"][g.cls] = {
            "same_faces": bool(same_mesh), "layered": g.cls in layered,
            "max": None if gap is None else 1000 * float(gap.max()),
            "share_within_0.1mm": None if gap is None else float(np.mean(gap < 1e-4))}
    folders["edit"] = saved(outfit.edit(parse_edits(pca=[f"{garment.cls}:0=1"])), os.path.join(work, name, "edit"))
    if can_validate:
        row["validator"] = {kind: validate(folder) for kind, folder in folders.items()}
    if can_blend:
        report = consumers.blender_check(os.path.join(fit_folder, "avatar.glb"))
        meshes = report["meshes"].values()
        row["blender"] = {"armatures": len(report["armatures"]), "meshes": sorted(report["meshes"]),
                          "weight_sum_error": max(max(abs(m["weight_sum_min"] - 1), abs(m["weight_sum_max"] - 1))
                                                  for m in meshes)}
    print(f"{name}: inside after t-pose {100 * row['repose']['t-pose']['inside_share']:.2f}% "
          f"(skinning {100 * row['repose']['t-pose']['inside_share_skinning']:.2f}%), walk "
          f"{100 * row['repose']['walk']['inside_share']:.2f}% "
          f"(skinning {100 * row['repose']['walk']['inside_share_skinning']:.2f}%); repose fitted "
          f"{row['repose_fitted_mm']:.4f} mm, edit unchanged {row['edit_unchanged_mm']:.4f} mm; "
          f"validator {row.get('validator')}", flush=True)
    return row


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scans", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", help="a folder of wardrobe scans (scan_*/) instead of making them")
    args = parser.parse_args()
    torch.set_num_threads(2)
    work = tempfile.mkdtemp(prefix="bench-avatar-")
    if args.data:
        folders = sorted(os.path.join(args.data, n) for n in os.listdir(args.data) if n.startswith("scan_"))
        folders = folders[: args.scans]
    else:
        folders = make_data(os.path.join(work, "scans"), args.scans, seed=1000 + args.seed, jobs=2)
    can_validate = consumers.validator_available() is None
    can_blend = consumers.blender_available() is None
    inputs = [("example", os.path.join(ROOT, "examples", "scan.ply"))]
    inputs += [(os.path.basename(f), os.path.join(f, "scan.ply")) for f in folders]
    rows = []
    for name, path in inputs:
        outfit = fit_scan(path, recipe="scan-fast", seed=args.seed)
        rows.append(measure(name, outfit, work, can_validate, can_blend))
    summary = {
        f"inside_share_{pose}_max": max(r["repose"][pose]["inside_share"] for r in rows) for pose in POSES}
    summary.update({f"inside_share_{pose}_skinning_max": max(r["repose"][pose]["inside_share_skinning"] for r in rows)
                    for pose in POSES})
    summary["repose_fitted_mm_max"] = max(r["repose_fitted_mm"] for r in rows)
    summary["edit_unchanged_mm_max"] = max(r["edit_unchanged_mm"] for r in rows)
    if can_validate:
        summary["validator_errors"] = sum(v["errors"] for r in rows for v in r["validator"].values())
        summary["validator_warnings"] = sum(v["warnings"] for r in rows for v in r["validator"].values())
        summary["validated_files"] = sum(len(r["validator"]) for r in rows)
    summary["save_seconds_median"] = float(np.median([r["save_seconds"] for r in rows]))
    write_result("avatar", {"data": os.path.abspath(args.data) if args.data else f"made, seed {1000 + args.seed}",
                            "validator": consumers.validator_available() or "gltf-validator 2.0.0-dev.3.10",
                            "blender": consumers.blender_available() or "installed",
                            "rows": rows, "summary": summary})


if __name__ == "__main__":
    main()
