"""Garment-decoder throughput against the machine's own bfloat16 GEMM rate (JSON in bench/results/decoder.json).

1. The machine: torch.matmul of a (chunk, W) by a (W, W) matrix in bfloat16 at the decoder's trunk width
   W = 312 (and 320, a multiple of 32), in GFLOP/s.
2. The decoder as the extraction evaluates it (`generate.udf_function`: body and code folded in, chunks of
   `extract_mesh`'s size) and as the fit's stages do (`GarmentModel.garment_udf` on a batch of canonical
   points), in bfloat16 (where the CPU has it) and float32: points/s and effective GFLOP/s (the multiply-adds
   of every layer, twice, per point).

Each rate is measured at one torch thread (each extraction runs on one, `fitting.parallel`) and at two (the
garment stages in the main process); the GEMM and the decoder are timed by turns, so that the host's load
falls on both alike. Targets: bfloat16 decoder >= 50 % of the bfloat16 GEMM rate at the same thread count,
float32 decoder >= 150k points/s.
Run: python bench/bench_decoder.py [--class upper] [--rounds 9] [--threads 1,2]
"""
import argparse
import inspect
import os
import sys
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import StolenShare, write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402
from smplicit_fit.garments.extract import extract_mesh  # noqa: E402
from smplicit_fit.garments.generate import fixed_code_decoder, udf_function  # noqa: E402
from smplicit_fit.garments.model import load_garment_model  # noqa: E402
from smplicit_fit.garments.precision import bf16_helps, network_precision  # noqa: E402

POINTS = 65536  # points per timed call: several chunks
CHUNK = inspect.signature(extract_mesh).parameters["chunk"].default  # points per network call in extraction
WIDTHS = (312, 320)


def decoder_flops(model, body, shape, z) -> int:
    """Floating-point operations per point: twice the multiply-adds of every layer of the folded decoder."""
    return 2 * sum(weight.shape[0] * weight.shape[1] for weight, _ in fixed_code_decoder(model, body, shape, z).layers)


def gemm_call(width: int):
    """POINTS rows through one bfloat16 (CHUNK, width) @ (width, width) product per chunk; its FLOPs."""
    generator = torch.Generator().manual_seed(0)
    a = torch.randn(CHUNK, width, generator=generator).bfloat16()
    b = torch.randn(width, width, generator=generator).bfloat16()

    def call():
        for _ in range(POINTS // CHUNK):
            torch.matmul(a, b)
    return call, 2 * POINTS * width * width


def decoder_calls(model, body, shape, z, bf16: bool) -> dict:
    """The decoder's paths as the extraction and the fit call them, POINTS points each."""
    lo, hi = model.box(body, shape)
    rng = np.random.default_rng(0)
    points = (lo + rng.random((POINTS, 3)) * (hi - lo)).astype(np.float32)
    field = udf_function(model, body, shape, z, bf16)
    batch = torch.as_tensor(points)[None]
    code = torch.as_tensor(z, dtype=torch.float32)[None]

    def extraction():
        for start in range(0, POINTS, CHUNK):
            field(points[start : start + CHUNK])

    def fit():
        with torch.no_grad(), network_precision(bf16):
            model.garment_udf(batch, body, shape, code)
    return {"extraction": extraction, "fit": fit}


def timed_by_turns(calls: dict, rounds: int) -> dict:
    """Median seconds of each call, the calls run in turn in every round (after one warm-up round)."""
    times = {name: [] for name in calls}
    for round_ in range(rounds + 1):
        for name, call in calls.items():
            started = time.perf_counter()
            call()
            if round_:
                times[name].append(time.perf_counter() - started)
    return {name: float(np.median(values)) for name, values in times.items()}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--class", dest="cls", default="upper")
    parser.add_argument("--rounds", type=int, default=9)
    parser.add_argument("--threads", default="1,2")
    args = parser.parse_args()
    body = load_body_model()
    shape = body.default_shape()
    model = load_garment_model(args.cls)
    z = model.latent.prototypes.get("tshirt", model.latent.mean) if args.cls == "upper" else model.latent.mean
    flops = decoder_flops(model, body, shape, z)
    result = {"class": args.cls, "points_per_call": POINTS, "chunk": CHUNK, "flops_per_point": flops,
              "bf16_hardware": bf16_helps(), "threads": {}}
    for threads in [int(t) for t in args.threads.split(",")]:
        torch.set_num_threads(threads)
        calls, gemm_flops = {}, {}
        for width in WIDTHS:
            calls[f"gemm_bf16_{width}"], gemm_flops[width] = gemm_call(width)
        for precision, bf16 in (("bf16", True), ("float32", False)):
            if bf16 and not bf16_helps():
                continue  # emulated bfloat16 is slower than float32; the networks do not use it there
            for path, call in decoder_calls(model, body, shape, z, bf16).items():
                calls[f"{path}_{precision}"] = call
        with StolenShare() as stolen:
            seconds = timed_by_turns(calls, args.rounds)
        entry = {"cpu_stolen_share": stolen.share, "gemm_bf16_gflops": {}, "decoder": {}}
        for width in WIDTHS:
            entry["gemm_bf16_gflops"][str(width)] = gemm_flops[width] / seconds[f"gemm_bf16_{width}"] / 1e9
        reference = entry["gemm_bf16_gflops"][str(WIDTHS[0])]
        for name, value in seconds.items():
            if name.startswith("gemm"):
                continue
            gflops = POINTS * flops / value / 1e9
            entry["decoder"][name] = {"points_per_s": POINTS / value, "gflops": gflops,
                                      "share_of_bf16_gemm": gflops / reference}
        result["threads"][str(threads)] = entry
        print(f"{threads} thread(s): bf16 GEMM " + ", ".join(f"W={w} {g:.0f}" for w, g in
                                                           entry["gemm_bf16_gflops"].items()) + " GFLOP/s", flush=True)
        for name, rates in entry["decoder"].items():
            print(f"  {name:18s} {rates['points_per_s'] / 1e3:7.0f}k points/s {rates['gflops']:6.0f} GFLOP/s "
                  f"({rates['share_of_bf16_gemm']:.0%} of the bf16 GEMM)", flush=True)
    result["targets"] = {"bf16_share_of_gemm": 0.5, "float32_points_per_s": 150_000}
    write_result("decoder", result)


if __name__ == "__main__":
    main()
