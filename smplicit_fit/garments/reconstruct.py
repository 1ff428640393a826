"""Recovering a garment's latent code from distance samples by optimising z only (the model stays fixed)."""
import numpy as np
import torch

from .model import GarmentModel
from .precision import network_precision


def fit_code(model: GarmentModel, body, shape, points, distances, iterations=300, points_per_step=8192, lr=0.03,
             latent_weight=1e-3, seed=0, init=None) -> np.ndarray:
    """z (Z,) minimising |C(P_beta(p), z) - d| + latent_weight * Mahalanobis(z) over the samples.

    points (N, 3) canonical frame, distances (N,) clipped at the class's d_max; init defaults to the stored
    code (mean or a named prototype) that explains the samples best, as the scan fitter starts.
    """
    generator = torch.Generator().manual_seed(seed)
    latent = model.latent
    points = torch.as_tensor(points, dtype=torch.float32)
    distances = torch.as_tensor(distances, dtype=torch.float32)
    with torch.no_grad():
        clusters = model.clusters(body, shape).float()
    start = best_stored_code(model, body, shape, points, distances, clusters, generator, 8192) if init is None else init
    z = torch.tensor(np.asarray(start, np.float32)[None], requires_grad=True)
    precision = torch.as_tensor(latent.precision, dtype=torch.float32)
    mean = torch.as_tensor(latent.mean, dtype=torch.float32)
    optimizer = torch.optim.Adam([z], lr=lr)
    for step in range(iterations):
        pick = torch.randint(0, len(points), (points_per_step,), generator=generator)
        with network_precision():
            predicted = model.garment_udf(points[pick][None], body, shape, z, clusters=clusters)[0].float()
        offset = z[0] - mean
        loss = (predicted - distances[pick]).abs().mean() + latent_weight * (offset @ precision @ offset) / len(offset)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        for group in optimizer.param_groups:
            group["lr"] = lr * (0.1 + 0.9 * (1 - step / iterations))
    return z.detach()[0].numpy().astype(np.float64)


def best_stored_code(model, body, shape, points, distances, clusters, generator=None, count=None) -> np.ndarray:
    """The mean code or the prototype with the lowest mean |C - d| over the samples (or `count` of them,
    drawn with `generator`): the starting code of every z optimisation."""
    if count is not None and len(points) > count:
        pick = torch.randint(0, len(points), (count,), generator=generator)
        points, distances = points[pick], distances[pick]
    candidates = [model.latent.mean] + list(model.latent.prototypes.values())
    costs = []
    with torch.no_grad(), network_precision():
        for code in candidates:
            z = torch.as_tensor(np.asarray(code, np.float32))[None]
            predicted = model.garment_udf(points[None], body, shape, z, clusters=clusters)[0].float()
            costs.append(float((predicted - distances).abs().mean()))
    return np.asarray(candidates[int(np.argmin(costs))])
