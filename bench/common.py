"""Shared helpers for benchmark scripts: timing medians, machine description, JSON output."""
import json
import os
import statistics
import sys
import time


def machine():
    """What the numbers depend on (`smplicit_fit.bench.machine`). bf16_hardware: the garment networks run in
    bfloat16 (AMX or AVX-512 BF16); without it they run in float32, several times slower, and every fit
    takes longer."""
    from smplicit_fit.bench.machine import describe_machine

    return describe_machine()


class StolenShare:
    """Share of the machine's CPU time the host took for other guests (`steal` in /proc/stat) while the
    block ran: on a shared virtual machine a fit's wall time grows with it, so a time is quoted with it.
    None where /proc/stat has no steal column (not Linux)."""

    def __enter__(self):
        self.start = _cpu_times()
        return self

    def __exit__(self, *exc):
        end = _cpu_times()
        if self.start is None or end is None:
            self.share = None
        else:
            total = sum(end) - sum(self.start)
            self.share = (end[7] - self.start[7]) / total if total > 0 else 0.0
        return False


def _cpu_times():
    try:
        with open("/proc/stat") as handle:
            fields = handle.readline().split()
    except OSError:
        return None
    # cpu user nice system idle iowait irq softirq steal [guest guest_nice]; guest time is in user already.
    return [int(v) for v in fields[1:9]] if fields and fields[0] == "cpu" and len(fields) >= 9 else None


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
