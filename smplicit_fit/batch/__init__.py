"""Many inputs in one run (`smplicit-fit batch`): resumable, on local worker processes or a Dask or Ray cluster."""
from .inputs import BatchInput, collect_inputs
from .run import BatchResult, run_batch
from .work import BatchSettings, fit_input

__all__ = ["BatchInput", "BatchResult", "BatchSettings", "collect_inputs", "fit_input", "run_batch"]
