"""`smplicit-fit train CLASS`: train a garment model on the synthetic wardrobe (resumable)."""
import json
import os
import shutil

import torch

from smplicit_fit.body import load_body_model
from smplicit_fit.config import load_toml
from smplicit_fit.errors import InputError
from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments.precision import bf16_helps
from smplicit_fit.garments.training import TrainingRecipe, make_training_garments, train
from smplicit_fit.resources import recipe_path
from smplicit_fit.wardrobe import catalog

from . import train_segment_cmd
from .progress import Progress


def add_arguments(parser):
    parser.add_argument("cls", metavar="CLASS", help=f"garment class ({', '.join(CLASSES)}), or segment: the network "
                                                     "that labels scans without labels")
    parser.add_argument("--out", required=True, help="work folder: data/, checkpoint.pt, CLASS.pt, log.jsonl, loss.png")
    parser.add_argument("--config", help="training recipe (default: the shipped smplicit_fit/recipes/train-CLASS.toml)")
    parser.add_argument("--body",
                        help="body model to train for: anny, smpl:FILE or smplx:FILE (default: the recipe's, anny)")
    parser.add_argument("--data", help="an existing wardrobe garments folder to train on (default: make OUT/data)")
    parser.add_argument("--device", default="cpu", choices=("cpu", "cuda"), help="cpu (default) or cuda when present")
    parser.add_argument("--jobs", type=int, default=2, help="processes for making the data (default 2)")
    parser.add_argument("--force", action="store_true", help="start again: discard OUT's checkpoint and data")


def _make_data(recipe, folder, jobs, progress):
    """The recipe's training garments, made once; a folder made with other settings is refused."""
    wanted = {"class": recipe.cls, "garments": recipe.data.garments, "seed": recipe.data.seed,
              "per_body": recipe.data.per_body}
    if recipe.data.boundary_share:  # recorded only when used, so that folders made before it still count
        wanted["boundary_share"] = recipe.data.boundary_share
    if recipe.data.boundary_types:
        wanted["boundary_types"] = list(recipe.data.boundary_types)
    if recipe.body != "anny":
        wanted["body"] = recipe.body
    stamp = os.path.join(folder, "made-with.json")
    if os.path.isfile(stamp):
        with open(stamp) as handle:
            if json.load(handle) != wanted:
                raise InputError(f"{folder} was made with other data settings; pass --force to remake it")
        return
    shutil.rmtree(folder, ignore_errors=True)
    with progress.bar(recipe.data.garments, f"{recipe.cls} training data", unit="garment") as bar:
        make_training_garments(recipe, folder, jobs, on_progress=bar.update)
    with open(stamp, "w") as handle:
        json.dump(wanted, handle)


def run(args):
    if args.cls == "segment":
        return train_segment_cmd.run(args)
    if args.cls not in CLASSES:
        raise InputError(f"unknown garment class {args.cls!r}; choose from {', '.join(CLASSES)}, or segment")
    if args.device == "cuda" and not torch.cuda.is_available():
        raise InputError("--device cuda: no CUDA device is available here")
    recipe = load_toml(args.config or recipe_path(f"train-{args.cls}.toml"), TrainingRecipe)
    if recipe.cls != args.cls:
        raise InputError(f"the recipe trains {recipe.cls!r}, not {args.cls!r}")
    known = [t.name for t in catalog.CATALOG[recipe.cls]]
    unknown = [t for t in recipe.data.boundary_types if t not in known]
    if unknown:
        raise InputError(f"data.boundary_types: {', '.join(unknown)} is not a {recipe.cls} type ({', '.join(known)})")
    recipe.body = load_body_model(args.body or recipe.body).name  # a checked spec, its path made absolute
    progress = Progress(args.quiet)
    if recipe.train.bf16 and args.device == "cpu" and not bf16_helps():
        progress.say("note: the recipe trains under bfloat16 autocast, which this CPU emulates (no AMX or AVX-512 "
                     "BF16): its steps run 1.6x to 14x slower than float32 steps on the CPUs measured; the recipe is "
                     "followed as written")
    if args.force and os.path.isdir(args.out):
        shutil.rmtree(args.out)
    os.makedirs(args.out, exist_ok=True)
    data_dir = args.data or os.path.join(args.out, "data")
    if not args.data:
        _make_data(recipe, data_dir, args.jobs, progress)
    with progress.bar(recipe.train.iterations, f"training {args.cls}", unit="it") as bar:
        def on_step(iteration, loss):
            bar.n = iteration
            bar.set_postfix_str(f"|C-D| {loss * 1000:.2f} mm", refresh=False)
            bar.refresh()

        model = train(recipe, data_dir, args.out, seed=args.seed, on_step=on_step, device=args.device)
    progress.say(f"wrote {args.out}/{args.cls}.pt ({sum(p.numel() for p in model.decoder.parameters())} parameters), "
                 f"loss curve {args.out}/loss.png")
    return 0
