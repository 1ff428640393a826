"""Training a garment class as in the paper (Sec. 3.3): cut encoder f(U) -> z_cut, auto-decoded z_style,
L = |C - D| + lambda_z |z|^2 with Gaussian noise on z, points uniform in the box and near the surface,
Adam with a learning rate that decays linearly over the second part of training.

Resumable: a checkpoint holds the networks, codes, optimiser and random states. The finished model gets
its latent statistics and prototypes from the training codes, and records the config and seed.
"""
import json
import os
import time
from dataclasses import asdict, dataclass, field

import numpy as np
import torch

from ..body import load_body_model
from ..determinism import deterministic_kernels
from ..errors import InputError
from ..garment_classes import CLASSES
from ..wardrobe import dataset
from .clusters import select_clusters
from .model import CLUSTERS, LATENT_DIMS, GarmentModel, LatentSpace
from .network import CutEncoder
from .training_data import TrainingSet, load_training_set


@dataclass
class DataConfig:
    garments: int = 400  # training garments made by the wardrobe
    seed: int = 1  # the wardrobe seed (training data); benchmarks hold out other seeds
    per_body: int = 8
    points: int = 50_000
    boundary_share: float = 0.0  # share of distance samples around the garments' open edges
    boundary_types: list[str] = field(default_factory=list)  # the garment types that share is for (empty: all)


@dataclass
class TrainConfig:
    iterations: int = 4000
    batch_garments: int = 16
    points_per_garment: int = 4096
    lr: float = 1e-3
    lr_final_fraction: float = 0.1
    decay_start: float = 0.5  # fraction of iterations after which the rate decays linearly
    latent_noise: float = 0.01
    latent_weight: float = 1e-4
    code_lr: float = 1e-2  # auto-decoded style codes move only when their garment is drawn: a larger step
    cut_norm: bool = False  # z_cut standardised over the training set (network.CutEncoder)
    bf16: bool = False  # bfloat16 autocast: fast with AMX or AVX-512 BF16, emulated and slower elsewhere; float32
                        # makes the same model on any CPU. The first layer stays float32 either way
    checkpoint_every: int = 250
    threads: int = 2


@dataclass
class TrainingRecipe:
    cls: str = "upper"
    body: str = "anny"
    data: DataConfig = field(default_factory=DataConfig)
    train: TrainConfig = field(default_factory=TrainConfig)


def make_training_garments(recipe: TrainingRecipe, folder: str, jobs: int = 2, on_progress=None):
    """The recipe's training garments under folder: its class, body and data settings."""
    data = recipe.data
    return dataset.generate_garments(
        folder, data.garments, [recipe.cls], seed=data.seed, jobs=jobs, garments_per_body=data.per_body,
        n_points=data.points, body_spec=recipe.body, on_progress=on_progress, boundary_share=data.boundary_share,
        boundary_types=data.boundary_types,
    )


def learning_rate(config: TrainConfig, iteration: int) -> float:
    start = config.decay_start * config.iterations
    if iteration < start:
        return config.lr
    t = (iteration - start) / max(1.0, config.iterations - start)
    return config.lr * (1 - t * (1 - config.lr_final_fraction))


@dataclass
class Trainer:
    recipe: TrainingRecipe
    data: TrainingSet
    model: GarmentModel
    encoder: CutEncoder
    styles: torch.nn.Parameter
    optimizer: torch.optim.Optimizer
    clusters: torch.Tensor  # (G, K, 3) cluster vertices of each training body
    rng: np.random.Generator
    device: str = "cpu"
    iteration: int = 0
    log: list = field(default_factory=list)

    def step(self):
        cfg = self.recipe.train
        n_garments, n_points = self.data.distances.shape
        batch = self.rng.choice(n_garments, size=min(cfg.batch_garments, n_garments), replace=False)
        pick = self.rng.integers(0, n_points, size=(len(batch), cfg.points_per_garment))
        batch_t = torch.as_tensor(batch, device=self.device)
        pick_t = torch.as_tensor(pick, device=self.device)
        points = self.data.points[batch_t[:, None], pick_t]
        target = self.data.distances[batch_t[:, None], pick_t]
        scale = learning_rate(cfg, self.iteration) / cfg.lr
        for group in self.optimizer.param_groups:
            group["lr"] = group["base_lr"] * scale
        with torch.autocast(self.device, dtype=torch.bfloat16, enabled=cfg.bf16):
            if cfg.cut_norm:  # standardised over the whole training set, the same codes as codes() gives
                z_cut = self.encoder(self.data.occlusion).float()[batch_t]
            else:
                z_cut = self.encoder(self.data.occlusion[batch_t]).float()
            z_style = self.styles[batch_t]
            z = torch.cat([z_cut, z_style], 1)
            noisy = z + cfg.latent_noise * torch.randn_like(z)
            bias = self.model.decoder.body_bias(self.clusters[batch_t])
            predicted = self.model.decoder(points, bias, noisy[:, : self.model.cut_dim], noisy[:, self.model.cut_dim :])
        distance_loss = (predicted.float() - target).abs().mean()
        latent_loss = cfg.latent_weight * z.square().sum(1).mean()
        loss = distance_loss + latent_loss
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()
        self.iteration += 1
        return distance_loss.item(), latent_loss.item()

    def codes(self) -> np.ndarray:
        with torch.no_grad():
            z_cut = self.encoder(self.data.occlusion).float()
        return torch.cat([z_cut, self.styles.detach()], 1).cpu().numpy().astype(np.float64)

    def state(self) -> dict:
        return {
            "iteration": self.iteration,
            "decoder": self.model.decoder.state_dict(),
            "encoder": self.encoder.state_dict(),
            "styles": self.styles.detach().clone(),
            "optimizer": self.optimizer.state_dict(),
            "numpy_rng": self.rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
            "cuda_rng": torch.cuda.get_rng_state() if self.device == "cuda" else None,
            "log": self.log,
        }

    def restore(self, state: dict) -> None:
        self.iteration = state["iteration"]
        self.model.decoder.load_state_dict(state["decoder"])
        self.encoder.load_state_dict(state["encoder"])
        with torch.no_grad():
            self.styles.copy_(state["styles"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.rng.bit_generator.state = state["numpy_rng"]
        torch.set_rng_state(state["torch_rng"])
        if self.device == "cuda" and state.get("cuda_rng") is not None:
            torch.cuda.set_rng_state(state["cuda_rng"])
        self.log = list(state["log"])


def box_margins(data: TrainingSet, clusters: np.ndarray, pad: float = 0.05):
    """How far garments reach beyond their bodies' cluster bounding boxes, per axis and side, plus `pad`."""
    lo = np.zeros(3)
    hi = np.zeros(3)
    for vertices, cl in zip(data.garment_vertices, clusters):
        lo = np.maximum(lo, cl.min(0) - vertices.min(0))
        hi = np.maximum(hi, vertices.max(0) - cl.max(0))
    return lo + pad, hi + pad


def build_trainer(recipe: TrainingRecipe, data_dir: str, seed: int, device: str = "cpu") -> Trainer:
    if recipe.cls not in CLASSES:
        raise ValueError(f"unknown class {recipe.cls}")
    cfg = recipe.train
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    body = load_body_model(recipe.body)
    data = load_training_set(data_dir, recipe.cls)
    if data.body_model != body.name:
        raise InputError(f"{data_dir} holds garments made on the {data.body_model!r} body, not {body.name!r}: "
                         f"make the data on the body you train for")
    pose_kind = GarmentModel(recipe.cls, [0], [0] * 3, [0] * 3).pose_kind
    with torch.no_grad():
        reference = body.canonical(body.default_shape(), pose_kind)[0].numpy()
        subset = data.garment_vertices[:: max(1, len(data.garment_vertices) // 150)]
        indices = select_clusters(reference, subset, CLUSTERS[recipe.cls], seed=seed)
        canonical = body.canonical(data.body_shapes.to(body.dtype), pose_kind)
        clusters = canonical[:, torch.as_tensor(indices)].float()
    lo, hi = box_margins(data, clusters.numpy())
    model = GarmentModel(recipe.cls, indices, lo, hi, body_model=body.name)
    cut_dim, style_dim = LATENT_DIMS[recipe.cls]
    encoder = CutEncoder(cut_dim, normalise=cfg.cut_norm)
    model.to(device)
    encoder.to(device)
    for name in ("points", "distances", "occlusion"):
        setattr(data, name, getattr(data, name).to(device))
    styles = torch.nn.Parameter(torch.zeros(len(data.types), style_dim, device=device))
    optimizer = torch.optim.Adam(
        [
            {"params": list(model.decoder.parameters()) + list(encoder.parameters()), "lr": cfg.lr, "base_lr": cfg.lr},
            {"params": [styles], "lr": cfg.code_lr, "base_lr": cfg.code_lr},
        ]
    )
    return Trainer(recipe, data, model, encoder, styles, optimizer, clusters.to(device), rng, device)


def finish(trainer: Trainer, seed: int) -> GarmentModel:
    """Attach latent statistics, prototypes and provenance to the trained model."""
    model = trainer.model.to("cpu")
    codes = trainer.codes()
    model.latent = LatentSpace.fit(codes, model.cut_dim, trainer.data.types)
    model.threshold = calibrate_threshold(trainer, codes)
    model.config = {"recipe": asdict(trainer.recipe), "seed": seed, "iterations": trainer.iteration,
                    "training_garments": len(codes)}
    return model


def calibrate_threshold(trainer: Trainer, codes: np.ndarray, quantile: float = 0.85,
                        samples_per_garment: int = 2000) -> float:
    """t_d: the level below which the trained field puts most points of the training surfaces, so that
    marching cubes finds a closed shell around them rather than fragments."""
    import trimesh

    model = trainer.model
    values = []
    with torch.no_grad():
        for g in range(0, len(codes), max(1, len(codes) // 40)):
            mesh = trimesh.Trimesh(trainer.data.garment_vertices[g], trainer.data.garment_faces[g], process=False)
            points, _ = trimesh.sample.sample_surface(mesh, samples_per_garment, seed=g)
            z = torch.as_tensor(codes[g : g + 1], dtype=torch.float32)
            bias = model.decoder.body_bias(trainer.clusters[g : g + 1].cpu())
            predicted = model.decoder(torch.as_tensor(points, dtype=torch.float32)[None], bias,
                                      z[:, : model.cut_dim], z[:, model.cut_dim :])
            values.append(predicted[0].numpy())
    return float(np.quantile(np.concatenate(values), quantile))


@deterministic_kernels()
def train(recipe: TrainingRecipe, data_dir: str, out_dir: str, seed: int, on_step=None,
          device: str = "cpu") -> GarmentModel:
    """Train (or resume from out_dir/checkpoint.pt) and write out_dir/<class>.pt, log.jsonl and loss.png."""
    cfg = recipe.train
    torch.set_num_threads(cfg.threads)
    os.makedirs(out_dir, exist_ok=True)
    trainer = build_trainer(recipe, data_dir, seed, device)
    checkpoint = os.path.join(out_dir, "checkpoint.pt")
    if os.path.exists(checkpoint):
        trainer.restore(torch.load(checkpoint, map_location="cpu", weights_only=False))
    started = time.perf_counter()
    running = []
    while trainer.iteration < cfg.iterations:
        distance_loss, latent_loss = trainer.step()
        running.append(distance_loss)
        if trainer.iteration % 25 == 0 or trainer.iteration == cfg.iterations:
            trainer.log.append(
                {
                    "iteration": trainer.iteration,
                    "distance_loss": float(np.mean(running)),
                    "latent_loss": latent_loss,
                    "lr": learning_rate(cfg, trainer.iteration),
                    "seconds": time.perf_counter() - started,
                }
            )
            running = []
        if on_step:
            on_step(trainer.iteration, distance_loss)
        if trainer.iteration % cfg.checkpoint_every == 0 or trainer.iteration == cfg.iterations:
            torch.save(trainer.state(), checkpoint + ".partial")
            os.replace(checkpoint + ".partial", checkpoint)
    model = finish(trainer, seed)
    model.save(os.path.join(out_dir, f"{recipe.cls}.pt"))
    with open(os.path.join(out_dir, "log.jsonl"), "w") as handle:
        for row in trainer.log:
            handle.write(json.dumps(row) + "\n")
    plot_losses(trainer.log, os.path.join(out_dir, "loss.png"), recipe.cls)
    return model


def plot_losses(log, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not log:
        return
    iterations = [row["iteration"] for row in log]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    ax.semilogy(iterations, [row["distance_loss"] * 1000 for row in log], label="|C - D| (mm)")
    ax.set_xlabel("iteration")
    ax.set_ylabel("mean distance error (mm)")
    ax.set_title(f"{title} garment model: training loss")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
