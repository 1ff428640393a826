"""bfloat16 evaluation of the garment networks where the CPU does it in hardware.

All five shipped networks were trained in float32. On CPUs with AMX or AVX-512 BF16 their trunks run
several times faster in bfloat16 (the first layer always stays float32, see network.py). Elsewhere
bfloat16 is emulated and slower, so it is used only where it helps."""
import functools

import torch


@functools.lru_cache(maxsize=None)
def bf16_helps() -> bool:
    probes = ("_is_amx_tile_supported", "_is_avx512_bf16_supported")
    return any(getattr(torch.cpu, name, lambda: False)() for name in probes)


def network_precision(enabled: bool | None = None):
    """Autocast context for garment-network evaluation: bfloat16 when `enabled` (default: where it helps)."""
    return torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16_helps() if enabled is None else enabled)
