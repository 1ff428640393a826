"""Adam over a stage's parameter groups, with its learning-rate schedule and early stop."""
import time

import numpy as np
import torch

from .fit_run import StageReport
from .recipe import OptimisedStage, learning_rate

PLATEAU = 20  # iterations per window of the stopping test: the mean of the last two windows is compared


def optimise(stage: OptimisedStage, groups, evaluate, on_iteration=None) -> StageReport:
    """Adam over parameter `groups` for the stage's iterations; evaluate() -> (loss, terms dict). Stops early
    when the loss improves by less than `stage.tolerance` (relative) over PLATEAU iterations."""
    started = time.perf_counter()
    optimizer = torch.optim.Adam(groups, lr=stage.lr)
    history = []
    terms = {}
    for iteration in range(stage.iterations):
        for group in optimizer.param_groups:
            group["lr"] = learning_rate(stage, iteration) * group.get("factor", 1.0)
        loss, terms = evaluate()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        history.append(loss.item())
        if on_iteration:
            on_iteration(iteration + 1, history[-1])
        if stage.tolerance > 0 and iteration >= 2 * PLATEAU:
            before = np.mean(history[-2 * PLATEAU : -PLATEAU])
            after = np.mean(history[-PLATEAU:])
            if before - after < stage.tolerance * abs(before):
                break
    return StageReport(
        name=stage.name,
        kind=stage.kind,
        iterations=len(history),
        first_loss=history[0] if history else None,
        final_loss=float(np.mean(history[-5:])) if history else None,
        terms={k: float(v.detach()) if torch.is_tensor(v) else float(v) for k, v in terms.items()},
        seconds=time.perf_counter() - started,
    )


def show_iterations(fit, stage):
    """The optimiser's per-iteration callback that feeds the fit's progress display (None without one)."""
    if fit.progress is None:
        return None
    return lambda iteration, loss: fit.progress(stage.name, iteration, stage.iterations, loss)
