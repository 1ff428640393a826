"""Body-layer speed: forward + backward at batch 1, and unposing 100k points near the body.

Targets (2 cores): forward+backward <= 25 ms, unpose of 100k points <= 150 ms.
Run: python bench/bench_body.py
"""
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import median_time, write_result  # noqa: E402

from smplicit_fit.body import load_body_model  # noqa: E402


def main():
    torch.set_num_threads(2)
    body = load_body_model("anny")
    shape = body.default_shape()
    pose = body.pose_preset("rest", shape) + 0.1 * torch.randn(1, 22, 3, generator=torch.Generator().manual_seed(0))

    def forward_backward():
        s = shape.clone().requires_grad_(True)
        p = pose.clone().requires_grad_(True)
        out = body(s, p)
        (out.vertices.square().sum() + out.joints.sum()).backward()

    def forward_only():
        with torch.no_grad():
            body(shape, pose)

    rng = np.random.default_rng(0)
    canonical = body.canonical(shape).detach()
    pick = rng.integers(0, canonical.shape[1], 100_000)
    near = canonical[:, pick] + torch.as_tensor(0.01 * rng.standard_normal((1, 100_000, 3)), dtype=torch.float32)
    posed = body.pose_points(near, shape, pose).detach()

    def unpose():
        with torch.no_grad():
            body.unpose_points(posed, shape, pose)

    def pose_fn():
        with torch.no_grad():
            body.pose_points(near, shape, pose)

    result = {
        "forward_backward_batch1": median_time(forward_backward, repeats=30),
        "forward_batch1_no_grad": median_time(forward_only, repeats=30),
        "unpose_100k": median_time(unpose, repeats=15),
        "pose_100k": median_time(pose_fn, repeats=15),
        "targets": {"forward_backward_batch1_s": 0.025, "unpose_100k_s": 0.150},
    }
    for key in ("forward_backward_batch1", "forward_batch1_no_grad", "unpose_100k", "pose_100k"):
        print(f"{key:28s} median {result[key]['median_s'] * 1000:7.1f} ms")
    write_result("body", result)


if __name__ == "__main__":
    main()
