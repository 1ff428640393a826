"""Making garment samples in bulk: bodies x garments, in parallel processes, reproducible from one seed.

Sample i's class is classes[i % len(classes)]. Bodies carry garments of one class each (up to
garments_per_body of them), so that a body's distance grid of that class's region is computed once.
Every random draw comes from a generator seeded by (seed, what, index), so the result does not depend
on how the work is split between processes.
"""
import json
import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass

import numpy as np
import torch

from ..body import load_body_model
from . import catalog, samples, storage
from .bodies import sample_shape
from .body_context import BodyContext
from .garment import EXPECTED_LOOPS, Garment

SAMPLE_POINTS = 50_000
MAX_ATTEMPTS = 6


@dataclass
class GarmentJob:
    index: int
    cls: str
    type_name: str | None = None


def body_rng(seed, body_index):
    return np.random.default_rng([seed, 0, body_index])


def garment_rng(seed, index, attempt):
    return np.random.default_rng([seed, 1, index, attempt])


def body_for(body_model, seed, body_index) -> BodyContext:
    shape = sample_shape(body_model, body_rng(seed, body_index))
    return BodyContext(body_model, torch.as_tensor(shape, dtype=body_model.dtype)[None])


def garment_problems(ctx: BodyContext, garment: Garment) -> list:
    """Why a built garment is not acceptable as data (empty list: it is)."""
    problems = []
    if len(garment.faces) < 500:
        return [f"only {len(garment.faces)} faces"]
    expected = EXPECTED_LOOPS.get((garment.cls, garment.type))
    if expected is not None and garment.boundary_loops != expected:
        problems.append(f"{garment.boundary_loops} boundary loops, expected {expected}")
    inside = ctx.distance(garment.pose).signed(garment.vertices) < -0.002
    if inside.mean() > 0.005:
        problems.append(f"{inside.mean():.1%} of vertices inside the body")
    return problems


def make_garment(ctx: BodyContext, job: GarmentJob, seed: int):
    """Build a garment for the job, redrawing its parameters if a draw gives an invalid garment."""
    notes = []
    for attempt in range(MAX_ATTEMPTS):
        rng = garment_rng(seed, job.index, attempt)
        garment = catalog.sample_garment(ctx, job.cls, rng, job.type_name)
        problems = garment_problems(ctx, garment)
        if not problems:
            garment.notes = notes
            return garment, rng
        notes.append(f"attempt {attempt}: {garment.type}: {'; '.join(problems)}")
    raise RuntimeError(f"garment {job.index} ({job.cls}): no valid draw in {MAX_ATTEMPTS} attempts: {notes[-1]}")


def sample_arrays(ctx: BodyContext, garment: Garment, rng, n_points=SAMPLE_POINTS, boundary_share=0.0) -> dict:
    lo, hi = catalog.region_box(ctx, garment.cls)
    points, distance = samples.distance_samples(garment, n_points, rng, box=(lo, hi),
                                                body_vertices=ctx.vertices[garment.pose],
                                                boundary_share=boundary_share)
    covered = samples.coverage(ctx, garment)
    occlusion = samples.occlusion_image(ctx, covered)
    return {
        "cls": storage.text_array(garment.cls),
        "type": storage.text_array(garment.type),
        "params": storage.text_array(garment.params),
        "pose": storage.text_array(garment.pose),
        "body_model": storage.text_array(ctx.body.name),
        "body_shape": ctx.shape[0].numpy().astype(np.float64),
        "garment_vertices": garment.vertices.astype(np.float32),
        "garment_faces": garment.faces.astype(np.int32),
        "covered": np.packbits(covered > 0.5),
        "occlusion": np.round(occlusion * 255).astype(np.uint8),
        "box_lo": lo.astype(np.float64),
        "box_hi": hi.astype(np.float64),
        "points": samples.quantise(points, lo, hi),
        "distance": distance.astype(np.float16),
    }


def _work_on_body(task):
    body_spec, seed, body_index, jobs, out_dir, n_points, boundary_share, boundary_types = task
    torch.set_num_threads(1)
    body_model = load_body_model(body_spec)
    ctx = body_for(body_model, seed, body_index)
    entries = []
    for job in jobs:
        garment, rng = make_garment(ctx, job, seed)
        share = boundary_share if not boundary_types or garment.type in boundary_types else 0.0
        arrays = sample_arrays(ctx, garment, rng, n_points, share)
        name = f"{job.cls}/{job.index:05d}.npz"
        storage.write_npz(os.path.join(out_dir, name), arrays)
        entries.append(
            {
                "index": job.index,
                "file": name,
                "class": garment.cls,
                "type": garment.type,
                "params": garment.params,
                "body_index": body_index,
                "body_shape": ctx.shape[0].tolist(),
                "faces": int(len(garment.faces)),
                "boundary_loops": garment.boundary_loops,
                "notes": garment.notes,
            }
        )
    return entries


def parallel_map(function, tasks, jobs):
    """Results of function(task) as they finish, in `jobs` fresh processes (one process: in this one).

    A worker that dies raises instead of hanging, and Ctrl-C stops the workers."""
    if jobs <= 1 or len(tasks) <= 1:
        yield from map(function, tasks)
        return
    executor = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"))
    try:
        futures = [executor.submit(function, task) for task in tasks]
        for future in as_completed(futures):
            yield future.result()
    finally:
        executor.shutdown(wait=False, cancel_futures=True)


def plan(n: int, classes, garments_per_body: int):
    """Body index -> the garment jobs it carries (all of one class)."""
    by_body = {}
    next_body = 0
    for cls in dict.fromkeys(classes):
        indices = [i for i in range(n) if classes[i % len(classes)] == cls]
        for start in range(0, len(indices), garments_per_body):
            by_body[next_body] = [GarmentJob(i, cls) for i in indices[start : start + garments_per_body]]
            next_body += 1
    return by_body


def generate_garments(
    out_dir, n, classes, seed=0, jobs=2, garments_per_body=8, n_points=SAMPLE_POINTS, body_spec="anny",
    on_progress=None, boundary_share=0.0, boundary_types=(),
):
    """Write n garment samples under out_dir/<class>/ and an index.json; returns the index entries.

    boundary_share: the share of distance samples drawn around the garments' open edges (see
    `samples.distance_samples`), for the garment types in boundary_types (empty: every type)."""
    for cls in classes:
        if cls not in catalog.CATALOG:
            raise ValueError(f"unknown garment class {cls!r}; expected some of {list(catalog.CATALOG)}")
        os.makedirs(os.path.join(out_dir, cls), exist_ok=True)
    boundary_types = tuple(boundary_types)
    tasks = [(body_spec, seed, b, js, out_dir, n_points, boundary_share, boundary_types)
             for b, js in sorted(plan(n, classes, garments_per_body).items())]
    entries = []
    for result in parallel_map(_work_on_body, tasks, jobs):
        entries.extend(result)
        if on_progress:
            on_progress(len(result))
    entries.sort(key=lambda e: e["index"])
    with open(os.path.join(out_dir, "index.json"), "w") as handle:
        json.dump({"seed": seed, "classes": list(classes), "garments_per_body": garments_per_body,
                   "boundary_share": boundary_share, "boundary_types": list(boundary_types), "samples": entries},
                  handle, indent=1)
    return entries
