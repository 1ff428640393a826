"""What a measured time depends on: the CPU (named well enough to tell two of one brand apart), its core
count and whether it does bfloat16 in hardware (the garment networks then run in bfloat16, see
garments/precision.py). Recorded beside every benchmark's numbers."""
import os
import platform

import torch


def cpu_model(cpuinfo: str = "/proc/cpuinfo") -> str:
    """The CPU's model name, with its family and model numbers where the name alone is generic: virtual
    machines often report only "AMD EPYC", for parts whose speeds differ by 2x."""
    fields = {}
    try:
        with open(cpuinfo) as handle:
            for line in handle:
                if not line.strip():
                    break  # the first processor's block is enough
                key, _, value = line.partition(":")
                fields[key.strip()] = value.strip()
    except OSError:
        pass
    name = fields.get("model name") or platform.processor() or platform.machine()
    if "cpu family" in fields and "model" in fields and not any(ch.isdigit() for ch in name):
        name = f"{name} (family {fields['cpu family']}, model {fields['model']})"
    return name


def describe_machine() -> dict:
    from ..garments.precision import bf16_helps

    return {
        "python": platform.python_version(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
        "cpu_count": os.cpu_count(),
        "processor": platform.processor() or platform.machine(),
        "cpu_model": cpu_model(),
        "bf16_hardware": bf16_helps(),
    }
