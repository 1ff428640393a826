"""Per-vertex garment labels: the label ids, their names, and reading/validating label files.

Convention (one integer per scan vertex): 0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair,
255 ignore (not used by the fitter). Labels travel as (N,) uint8 arrays.
"""
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..garment_classes import IGNORE_LABEL, LABELS

# The one label table (garment_classes.LABELS) by value, with the ignore label.
LABEL_NAMES = {**{value: name for name, value in LABELS.items()}, IGNORE_LABEL: "ignore"}
LABEL_IDS = {name: value for value, name in LABEL_NAMES.items()}
VALID_LABELS = np.array(sorted(LABEL_NAMES), dtype=np.int64)
_VALID_TEXT = "{0..5, 255}"


def validate_labels(values, n_vertices: int, source: str) -> np.ndarray:
    """Check raw label values (any numeric array) against the convention and return them as (N,) uint8.

    `source` names where the values came from (a file name, 'the label property of scan.ply') for the
    one-line InputError raised when the count differs from `n_vertices`, values are not integers, or
    a value is outside {0..5, 255}.
    """
    values = np.asarray(values)
    if values.ndim == 2 and 1 in values.shape:
        values = values.ravel()
    if values.ndim != 1:
        raise InputError(f"{source} has shape {values.shape}: expected one label per vertex ({n_vertices})")
    if len(values) != n_vertices:
        raise InputError(
            f"{source} has {len(values)} labels but the scan has {n_vertices} vertices: "
            "give one label per vertex, in vertex order"
        )
    if values.dtype.kind == "b" or values.dtype.kind not in "iuf":
        raise InputError(f"{source} holds {values.dtype} values: labels must be integers in {_VALID_TEXT}")
    if values.dtype.kind == "f":
        finite = np.isfinite(values)
        if not finite.all() or np.any(values != np.round(values)):
            raise InputError(f"{source} holds non-integer labels: labels must be integers in {_VALID_TEXT}")
    as_int = values.astype(np.int64)
    bad = ~np.isin(as_int, VALID_LABELS)
    if bad.any():
        examples = ", ".join(str(v) for v in np.unique(as_int[bad])[:5])
        raise InputError(
            f"{source} has {int(bad.sum())} labels outside {_VALID_TEXT} (e.g. {examples}): "
            "use 0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair, 255 ignore"
        )
    return as_int.astype(np.uint8)


def read_labels(path, n_vertices: int) -> np.ndarray:
    """Labels (n_vertices,) uint8 from a .npy array or a .txt file with one integer per line.

    Raises InputError for a missing/unreadable file, another extension, or values that break the
    convention (see validate_labels).
    """
    path = Path(path)
    name = path.name
    if not path.is_file():
        raise InputError(f"labels file {path} not found: check the --labels path")
    suffix = path.suffix.lower()
    try:
        if suffix == ".npy":
            values = np.load(path, allow_pickle=False)
        elif suffix == ".txt":
            values = np.loadtxt(path, dtype=np.float64, ndmin=1, comments="#")
        else:
            raise InputError(
                f"labels file {name} has extension {path.suffix!r}: use .npy or .txt (one integer per line)"
            )
    except InputError:
        raise
    except Exception as error:  # numpy's parse/format errors, OSError
        reason = (str(error).strip().splitlines() or [type(error).__name__])[0]
        raise InputError(
            f"cannot read labels file {name} ({reason}): use .npy or .txt with one integer per line"
        ) from None
    if suffix == ".txt" and values.ndim != 1:
        raise InputError(f"labels file {name} has {values.shape[1]} columns: put one integer per line")
    return validate_labels(values, n_vertices, f"labels file {name}")
