"""Training the scan segmentation on its examples (`data`).

Every training scan gives `points_per_scan` random points of each of its two body fits (their network inputs,
`features.network_input`); a step is cross-entropy over a batch drawn from all of them, the colour block of
each row dropped at random (a colourless scan gives the network zeros there), Adam with a cosine decay.
The data's last scans are held out and scored on all their points as training goes (vertex accuracy of the
network alone, with and without colour); the finished model keeps its recipe, seed and those scores.
"""
import json
import time
from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch import nn

from ..determinism import deterministic_kernels
from ..errors import InputError
from ..garment_classes import IGNORE_LABEL
from .data import SegmentData, read_example
from .features import COLOUR_START, CONTEXT_STEPS, FEATURE_NAMES, network_input, without_colour
from .network import SegmentNet


@dataclass
class SegmentTrain:
    iterations: int = 6000
    batch: int = 4096
    points_per_scan: int = 4000  # of each of a training scan's two body fits
    lr: float = 0.002
    lr_final_fraction: float = 0.05
    width: int = 256
    layers: int = 3
    colour_dropout: float = 0.4  # share of rows seen without their colours
    held_out: int = 20  # the data's last scans, scored and never trained on
    evaluate_every: int = 1000
    threads: int = 2


@dataclass
class SegmentRecipe:
    body: str = "anny"
    data: SegmentData = field(default_factory=SegmentData)
    train: SegmentTrain = field(default_factory=SegmentTrain)


FLAGS = COLOUR_START + len(FEATURE_NAMES) * np.arange(1 + len(CONTEXT_STEPS))  # each copy's has_colour


def _pool(folder, indices, per_scan, rng) -> tuple:
    """(inputs (M, D) float32, labels (M,) int64): per_scan random points of both body fits of each scan."""
    inputs, labels = [], []
    for k in indices:
        arrays = read_example(folder, k)
        neighbours = arrays["neighbours"].astype(np.int64)
        for key in ("first", "second"):
            chosen = rng.choice(len(neighbours), min(per_scan, len(neighbours)), replace=False)
            inputs.append(network_input(arrays[key], neighbours)[chosen])
            labels.append(arrays["labels"][chosen].astype(np.int64))
    return torch.as_tensor(np.concatenate(inputs)), torch.as_tensor(np.concatenate(labels))


def standardisation(inputs: torch.Tensor) -> tuple:
    """(mean, scale) (D,) over the training rows (all coloured); the colour flags stay 0/1."""
    mean, scale = inputs.mean(0), inputs.std(0).clamp_min(1e-4)
    mean[FLAGS], scale[FLAGS] = 0.0, 1.0
    return mean, scale


def held_out_accuracy(net: SegmentNet, folder: str, indices, colour: bool) -> list:
    """Vertex accuracy of the network alone on every point of each scan's second body fit."""
    scores = []
    with torch.no_grad():
        for k in indices:
            arrays = read_example(folder, k)
            inputs = torch.as_tensor(network_input(arrays["second"], arrays["neighbours"].astype(np.int64)))
            predicted = net(inputs if colour else without_colour(inputs)).argmax(1).numpy()
            known = arrays["labels"] != IGNORE_LABEL
            scores.append(float(np.mean(predicted[known] == arrays["labels"][known])))
    return scores


@deterministic_kernels()
def train_segmenter(recipe: SegmentRecipe, folder: str, seed: int, on_step=None) -> dict:
    """The trained network's file contents (state, recipe, seed, held-out scores) from the examples in folder."""
    config = recipe.train
    if not 0 <= config.held_out < recipe.data.scans:
        raise InputError(f"train.held_out ({config.held_out}) must be 0 or more and fewer than data.scans "
                         f"({recipe.data.scans})")
    torch.set_num_threads(config.threads)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    count = recipe.data.scans - config.held_out
    inputs, labels = _pool(folder, range(count), config.points_per_scan, rng)
    held_out = range(count, recipe.data.scans)
    net = SegmentNet(inputs.shape[1], config.width, config.layers)
    net.mean[:], net.scale[:] = standardisation(inputs)
    optimiser = torch.optim.Adam(net.parameters(), lr=config.lr)
    loss_function = nn.CrossEntropyLoss(ignore_index=IGNORE_LABEL)
    log = []
    started = time.perf_counter()
    for iteration in range(config.iterations):
        progress = iteration / max(config.iterations - 1, 1)
        cosine = 0.5 * (1 + np.cos(np.pi * progress))
        for group in optimiser.param_groups:
            group["lr"] = config.lr * (config.lr_final_fraction + (1 - config.lr_final_fraction) * cosine)
        rows = torch.as_tensor(rng.integers(0, len(inputs), config.batch))
        batch = without_colour(inputs[rows], torch.as_tensor(rng.random(config.batch) < config.colour_dropout))
        loss = loss_function(net(batch), labels[rows])
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        if on_step:
            on_step(iteration, float(loss.detach()))
        if held_out and ((iteration + 1) % config.evaluate_every == 0 or iteration + 1 == config.iterations):
            log.append({"iteration": iteration + 1, "loss": float(loss.detach()),
                        "seconds": time.perf_counter() - started,
                        "held_out_accuracy": float(np.median(held_out_accuracy(net, folder, held_out, True))),
                        "held_out_accuracy_colourless": float(np.median(held_out_accuracy(net, folder, held_out,
                                                                                           False)))})
    return {"state": net.state_dict(), "features": list(FEATURE_NAMES), "inputs": int(inputs.shape[1]),
            "width": config.width, "layers": config.layers, "seed": seed,
            "recipe": json.loads(json.dumps(asdict(recipe))), "log": log}
