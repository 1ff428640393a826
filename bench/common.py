"""Shared helpers for benchmark scripts: timing medians, machine description, JSON output."""
import json
import os
import platform
import statistics
import sys
import time

import torch


def machine():
    return {
        "python": platform.python_version(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
        "cpu_count": os.cpu_count(),
        "processor": platform.processor() or platform.machine(),
    }


def median_time(fn, repeats=15, warmup=2):
    """Median and spread (seconds) of `repeats` calls after `warmup` calls."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return {"median_s": statistics.median(times), "min_s": min(times), "max_s": max(times), "repeats": repeats}


def write_result(name, result):
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, f"{name}.json")
    result = {"benchmark": name, "machine": machine(), **result}
    with open(path, "w") as handle:
        json.dump(result, handle, indent=2)
    print(f"wrote {path}", file=sys.stderr)
    return path
