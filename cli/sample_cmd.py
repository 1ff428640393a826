"""`smplicit-fit sample CLASS`: a garment from the garment model, by prototype, code, random draw or PCA edit."""
import json
import os

import numpy as np
import torch
import trimesh

from smplicit_fit import render
from smplicit_fit.body import load_body_model
from smplicit_fit.errors import InputError
from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments.generate import garment_mesh, pose_mesh
from smplicit_fit.garments.model import TRUNCATION_SDS, load_garment_model
from smplicit_fit.garments.sampling import random_code
from smplicit_fit.staging import staged_output

from .body_cmd import parse_key_values
from .progress import Progress


def add_arguments(parser):
    parser.add_argument("cls", metavar="CLASS", help=f"garment class: {', '.join(CLASSES)}")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--prototype", help="a named prototype (see --list)")
    which.add_argument("--z", help="a latent code, comma separated")
    which.add_argument("--random", action="store_true",
                       help=f"a random draw from the stored latent distribution (each PCA coordinate within "
                            f"{TRUNCATION_SDS:g} sd, drawn again where it gives no garment; --seed picks it)")
    parser.add_argument("--pca", nargs="*", default=[], metavar="K=V",
                        help="move along PCA direction K by V standard deviations")
    parser.add_argument("--shape", nargs="*", default=[], metavar="K=V", help="body shape values")
    parser.add_argument("--pose", default="a_pose", choices=("a_pose", "t_pose", "rest"),
                        help="pose of the posed output")
    parser.add_argument("--resolution", type=int, default=256, help="effective grid resolution (default 256)")
    parser.add_argument("--model", help="a garment model file (default: the shipped one)")
    parser.add_argument("--list", action="store_true", help="list the prototypes and exit")
    parser.add_argument("--out", help="output folder")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def choose_code(model, args, body, shape) -> np.ndarray:
    """The code (Z,) the arguments ask for; a --random one is checked to give a garment on the shaped body."""
    latent = model.latent
    if args.z:
        try:
            z = np.array([float(v) for v in args.z.split(",")])
        except ValueError:
            raise InputError(f"--z must be {model.z_dim} comma-separated numbers")
        if len(z) != model.z_dim:
            raise InputError(f"--z has {len(z)} values; the {model.cls} model takes {model.z_dim}")
    elif args.random:
        z = random_code(model, body, shape, np.random.default_rng(args.seed), resolution=args.resolution)
    elif args.prototype:
        if args.prototype not in latent.prototypes:
            raise InputError(f"no prototype {args.prototype!r}; the {model.cls} model has "
                             f"{', '.join(sorted(latent.prototypes))}")
        z = latent.prototypes[args.prototype].copy()
    else:
        z = latent.mean.copy()
    for key, value in parse_key_values(args.pca, "--pca").items():
        try:
            k = int(key)
        except ValueError:
            raise InputError(f"--pca takes a component number, got {key!r}")
        if not 0 <= k < model.z_dim:
            raise InputError(f"--pca component {k} out of range 0..{model.z_dim - 1}")
        z = latent.moved_along(z, k, value)
    return z


def run(args):
    model = load_garment_model(args.cls, args.model)
    if args.list:
        print("\n".join(sorted(model.latent.prototypes)))
        return 0
    if not args.out:
        raise InputError("--out is required (or --list)")
    if not 32 <= args.resolution <= 1024:
        raise InputError("--resolution must lie between 32 and 1024")
    progress = Progress(args.quiet)
    body = load_body_model(model.body_model)
    model.check_body(body)
    try:
        shape = body.shape_from_dict(parse_key_values(args.shape))
    except ValueError as error:
        raise InputError(str(error))
    z = choose_code(model, args, body, shape)
    with staged_output(args.out, args.force) as staging:
        mesh = garment_mesh(model, body, shape, torch.as_tensor(z), resolution=args.resolution)
        if len(mesh.faces) == 0:
            raise InputError("this code gives an empty garment; try another")
        pose = body.pose_preset(args.pose, shape)
        posed = pose_mesh(model, body, mesh, shape, pose)
        with torch.no_grad():
            body_canonical = body.canonical(shape, model.pose_kind)[0].numpy()
            body_posed = body.forward(shape, pose).vertices[0].numpy()
        os.makedirs(os.path.join(staging, "canonical"))
        canonical = os.path.join(staging, "canonical")
        trimesh.Trimesh(mesh.vertices, mesh.faces, process=False).export(os.path.join(canonical, f"{args.cls}.ply"))
        trimesh.Trimesh(body_canonical, body.faces, process=False).export(os.path.join(canonical, "body.ply"))
        trimesh.Trimesh(posed.vertices, posed.faces, process=False).export(os.path.join(staging, f"{args.cls}.ply"))
        trimesh.Trimesh(body_posed, body.faces, process=False).export(os.path.join(staging, "body.ply"))
        colour = render.PALETTE[args.cls]
        views = []
        for vertices, garment in ((body_canonical, mesh), (body_posed, posed)):
            drawables = [render.Drawable(vertices, body.faces, color=render.PALETTE["skin"]),
                         render.Drawable(garment.vertices, garment.faces, color=colour)]
            views += render.render_views(drawables, ("front", "side"), 400)
        render.save_png(os.path.join(staging, "preview.png"), render.hstack(views))
        with open(os.path.join(staging, "garment.json"), "w") as handle:
            json.dump({"class": args.cls, "z": z.tolist(), "z_cut": z[: model.cut_dim].tolist(),
                       "z_style": z[model.cut_dim :].tolist(),
                       "shape": dict(zip(body.shape_names, shape[0].tolist())), "pose": args.pose,
                       "resolution": args.resolution, "faces": int(len(mesh.faces))}, handle, indent=2)
    progress.say(f"wrote {args.out}/{args.cls}.ply (posed), canonical/{args.cls}.ply and preview.png")
    return 0
