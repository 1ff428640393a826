"""`smplicit-fit body`: the body model alone, as a first thing to run and look at."""
import json
import os

import numpy as np
import torch
import trimesh

from smplicit_fit import render
from smplicit_fit.body import load_body_model
from smplicit_fit.errors import InputError
from smplicit_fit.staging import staged_output

from .progress import Progress

POSE_NAMES = {"t": "t_pose", "t_pose": "t_pose", "a_star": "a_star", "a": "a_pose", "a_pose": "a_pose", "rest": "rest"}


def add_arguments(parser):
    parser.add_argument("--out", required=True, help="output folder (body.ply, preview.png, body.json)")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--shape", nargs="*", default=[], metavar="K=V",
                        help="shape values, e.g. weight=0.8 height=0.3")
    parser.add_argument("--pose", default="t", choices=sorted(POSE_NAMES), help="t (T-pose), a_star, a_pose or rest")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def parse_key_values(items, what="--shape"):
    values = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise InputError(f"{what} takes key=value pairs, got {item!r}")
        try:
            values[key.strip()] = float(value)
        except ValueError:
            raise InputError(f"{what} {key}: {value!r} is not a number")
    return values


def run(args):
    progress = Progress(args.quiet)
    body = load_body_model(args.body)
    try:
        shape = body.shape_from_dict(parse_key_values(args.shape))
    except ValueError as error:
        raise InputError(str(error))
    kind = POSE_NAMES[args.pose]
    with torch.no_grad():
        output = body.forward(shape, body.pose_preset(kind, shape))
    vertices = output.vertices[0].numpy()
    with staged_output(args.out, args.force) as staging:
        trimesh.Trimesh(vertices, body.faces, process=False).export(os.path.join(staging, "body.ply"))
        drawable = render.Drawable(vertices, body.faces, color=render.PALETTE["skin"])
        views = render.render_views([drawable], ("front", "side", "back"), height=480)
        render.save_png(os.path.join(staging, "preview.png"), render.hstack(views))
        record = {
            "body_model": body.name,
            "shape": dict(zip(body.shape_names, shape[0].tolist())),
            "pose": kind,
            "joints": dict(zip(body.joint_names, np.round(output.joints[0].numpy(), 5).tolist())),
            "frame": "metres, y up, facing +z",
            "height_m": float(np.ptp(vertices[:, 1])),
        }
        with open(os.path.join(staging, "body.json"), "w") as handle:
            json.dump(record, handle, indent=2)
    progress.say(f"wrote {args.out}/body.ply and {args.out}/preview.png ({kind}, height {record['height_m']:.2f} m)")
    return 0
