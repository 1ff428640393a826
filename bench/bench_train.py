"""Training cost of the shipped recipes on this machine: what `make weights` would take, class by class.

Target (2 cores): a few hours for all five classes together, data included. A full retrain takes hours,
so this measures its two parts and multiplies them out: the wardrobe's rate on two small samples of each
recipe's data (the same settings, fewer garments: their difference is the rate, the rest the workers'
start, paid once), and the median time of a training step built from the
recipe (a step's cost depends on its batch, points and network, not on how many garments the set holds,
except for recipes that standardise z_cut over the set: their encoder sees every image at each step).
Recipes that ask for bfloat16 autocast are also timed in float32: without bfloat16 hardware the autocast
is emulated and costs more than it saves.
Without bfloat16 hardware a step under the emulated autocast takes 14x the float32 one (26 s against
1.9 s for upper on a 2-core AMD EPYC); a run over the four recipes that then asked for it took about
20 min there. On a 2-core Xeon with AVX-512 but no BF16 it is 2.3x (5.6 s against 2.4 s for upper's
earlier recipe). No shipped recipe asks for it now.
Classes an earlier run timed on the same kind of machine are kept, so one changed recipe can be re-timed
alone; the totals are over every class kept.
Run: python bench/bench_train.py [--classes upper,pants] [--garments 16] [--steps 6]
"""
import argparse
import copy
import json
import os
import sys
import tempfile
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import StolenShare, machine, median_time, write_result  # noqa: E402

from smplicit_fit.config import load_toml  # noqa: E402
from smplicit_fit.garment_classes import CLASSES  # noqa: E402
from smplicit_fit.garments.training import TrainingRecipe, build_trainer, make_training_garments  # noqa: E402
from smplicit_fit.resources import recipe_path  # noqa: E402

TARGET_HOURS = 4.0
RESULT_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "train.json")


def recipe_fields(recipe: TrainingRecipe) -> dict:
    """What a row's times were multiplied out from: a row with other values timed another recipe."""
    return {"data_garments": recipe.data.garments, "iterations": recipe.train.iterations,
            "points_per_garment": recipe.train.points_per_garment, "recipe_bf16": recipe.train.bf16}


def earlier_classes() -> dict:
    """The classes of the last run that it timed on this kind of machine (times from others do not add up)
    with the recipe as it stands."""
    if not os.path.isfile(RESULT_PATH):
        return {}
    with open(RESULT_PATH) as handle:
        earlier = json.load(handle)
    here = machine()
    if any(earlier.get("machine", {}).get(k) != here[k]
           for k in ("cpu_model", "cpu_count", "threads", "bf16_hardware")):
        return {}
    kept = {}
    for cls, entry in earlier.get("classes", {}).items():
        now = recipe_fields(load_toml(recipe_path(f"train-{cls}.toml"), TrainingRecipe))
        if all(entry.get(k) == v for k, v in now.items()):
            kept[cls] = entry
    return kept


def data_seconds(recipe: TrainingRecipe, folder: str, garments: int) -> float:
    sample = copy.deepcopy(recipe)
    sample.data.garments = garments
    start = time.perf_counter()
    make_training_garments(sample, folder)
    return time.perf_counter() - start


def data_cost(recipe: TrainingRecipe, folder: str, garments: int) -> dict:
    """Seconds per garment and the workers' start, from samples of `garments` and three times as many.

    A run pays its worker processes' start (torch, the body model) once; in a sample of 16 garments it was
    a third of the time (skirt: 1.9 s a garment against 1.24 s over the 240 of a real run)."""
    small = data_seconds(recipe, folder, garments)
    with tempfile.TemporaryDirectory() as larger:
        large = data_seconds(recipe, larger, 3 * garments)
    per_garment = max(large - small, 0.0) / (2 * garments)
    return {"data_s_per_garment": per_garment, "data_start_s": max(small - per_garment * garments, 0.0),
            "data_sample_s": [small, large]}


def step_seconds(recipe: TrainingRecipe, folder: str, steps: int, bf16: bool) -> dict:
    recipe = copy.deepcopy(recipe)
    recipe.train.bf16 = bf16
    trainer = build_trainer(recipe, folder, seed=0)
    if recipe.train.cut_norm:
        # The encoder standardises its codes over every training image, so each step encodes the whole set:
        # time it on as many images as the recipe makes (hair: 0.83 s a step over its 160, 0.42-0.56 s over 16).
        occlusion = trainer.data.occlusion
        copies = -(-recipe.data.garments // len(occlusion))
        trainer.data.occlusion = occlusion.repeat(copies, 1, 1, 1)[: recipe.data.garments]
    with StolenShare() as stolen:  # the two warm-up steps allocate and warm the caches
        timing = median_time(trainer.step, repeats=steps, warmup=2)
    return {**timing, "stolen_share": stolen.share}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--classes", default="upper,pants,skirt,shoes,hair")
    parser.add_argument("--garments", type=int, default=16,
                        help="garments made to time the data (per class; then 3x as many)")
    parser.add_argument("--steps", type=int, default=6, help="timed training steps per precision")
    args = parser.parse_args()
    result = {"target_hours": TARGET_HOURS, "garments_timed": args.garments, "classes": earlier_classes()}
    print(f"{'class':6} {'data h':>7} {'iters':>6} {'points':>6} {'recipe s/it':>11} {'float32 s/it':>12} "
          f"{'recipe h':>8} {'float32 h':>9}")
    for cls in args.classes.split(","):
        recipe = load_toml(recipe_path(f"train-{cls}.toml"), TrainingRecipe)
        # A step draws min(batch, set size): fewer would time a cheaper step.
        if args.garments < recipe.train.batch_garments:
            parser.error(f"--garments {args.garments}: {cls}'s steps draw {recipe.train.batch_garments} garments; "
                         "make at least that many")
        torch.set_num_threads(recipe.train.threads)
        with tempfile.TemporaryDirectory() as folder:
            data = data_cost(recipe, folder, args.garments)
            as_recipe = step_seconds(recipe, folder, args.steps, recipe.train.bf16)
            float32 = step_seconds(recipe, folder, args.steps, False) if recipe.train.bf16 else as_recipe
        data_h = (data["data_start_s"] + data["data_s_per_garment"] * recipe.data.garments) / 3600
        recipe_h = data_h + as_recipe["median_s"] * recipe.train.iterations / 3600
        float32_h = data_h + float32["median_s"] * recipe.train.iterations / 3600
        result["classes"][cls] = {
            **recipe_fields(recipe), **data, "data_hours": data_h,
            "step_recipe": as_recipe, "step_float32": float32, "hours_recipe": recipe_h, "hours_float32": float32_h,
        }
        print(f"{cls:6} {data_h:7.2f} {recipe.train.iterations:6d} {recipe.train.points_per_garment:6d} "
              f"{as_recipe['median_s']:11.3f} {float32['median_s']:12.3f} {recipe_h:8.2f} {float32_h:9.2f}", flush=True)
        result["classes"] = {c: result["classes"][c] for c in CLASSES if c in result["classes"]}  # the usual order
        total_recipe = sum(entry["hours_recipe"] for entry in result["classes"].values())
        total_float32 = sum(entry["hours_float32"] for entry in result["classes"].values())
        result["total_hours_recipe"] = total_recipe
        result["total_hours_float32"] = total_float32
        # After every class: emulated bfloat16 steps are slow, a stopped run keeps its rows.
        write_result("train", result)
    print(f"all {len(result['classes'])} classes: {total_recipe:.2f} h as the recipes say, "
          f"{total_float32:.2f} h in float32 (target <= {TARGET_HOURS} h)")


if __name__ == "__main__":
    main()
