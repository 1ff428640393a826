"""`smplicit-fit train segment`: the scan segmentation network from its recorded recipe (train-segment.toml):
its examples made once in OUT/data (resumable), then trained; writes OUT/segment.pt and OUT/log.jsonl."""
import json
import os
import shutil
from dataclasses import asdict

import torch

from smplicit_fit.body import load_body_model
from smplicit_fit.config import load_toml
from smplicit_fit.errors import InputError
from smplicit_fit.resources import recipe_path
from smplicit_fit.segmentation.data import make_examples
from smplicit_fit.segmentation.training import SegmentRecipe, train_segmenter

from .progress import Progress


def _data_folder(recipe: SegmentRecipe, folder: str, jobs: int, progress: Progress) -> None:
    """The recipe's examples in folder, made where missing; a folder made with other settings is refused.
    The scan count may differ: example k depends on the seed and k alone, so more scans extend a folder."""
    wanted = {"body": recipe.body, **asdict(recipe.data)}
    stamp = os.path.join(folder, "made-with.json")
    if os.path.isfile(stamp):
        with open(stamp) as handle:
            made = json.load(handle)
        if {**made, "scans": recipe.data.scans} != wanted:
            raise InputError(f"{folder} was made with other data settings; pass --force to remake it")
    os.makedirs(folder, exist_ok=True)
    with open(stamp + ".part", "w") as handle:
        json.dump(wanted, handle, indent=2)
    os.replace(stamp + ".part", stamp)
    with progress.bar(recipe.data.scans, "segmentation examples (scan, body fit, features)", unit="scan") as bar:
        make_examples(recipe.data, folder, recipe.body, jobs, on_progress=bar.update)


def run(args):
    if args.device == "cuda":
        raise InputError("--device cuda: the segmentation trains on the CPU (minutes)")
    recipe = load_toml(args.config or recipe_path("train-segment.toml"), SegmentRecipe)
    recipe.body = load_body_model(args.body or recipe.body).name
    progress = Progress(args.quiet)
    if args.force and os.path.isdir(args.out):
        shutil.rmtree(args.out)
    os.makedirs(args.out, exist_ok=True)
    data_dir = args.data or os.path.join(args.out, "data")
    _data_folder(recipe, data_dir, args.jobs, progress)
    with progress.bar(recipe.train.iterations, "training segment", unit="it") as bar:
        def on_step(iteration, loss):
            bar.n = iteration + 1
            bar.set_postfix_str(f"cross-entropy {loss:.3f}", refresh=False)
            bar.refresh()

        record = train_segmenter(recipe, data_dir, seed=args.seed, on_step=on_step)
    with open(os.path.join(args.out, "log.jsonl"), "w") as handle:
        handle.writelines(json.dumps(row) + "\n" for row in record["log"])
    path = os.path.join(args.out, "segment.pt")
    torch.save(record, path + ".part")
    os.replace(path + ".part", path)
    last = record["log"][-1]
    progress.say(f"wrote {path}: held-out vertex accuracy {last['held_out_accuracy']:.1%} with colour, "
                 f"{last['held_out_accuracy_colourless']:.1%} without")
    return 0
