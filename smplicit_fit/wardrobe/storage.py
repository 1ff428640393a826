"""Sample files: numpy archives written byte-for-byte reproducibly (fixed zip timestamps, sorted keys)."""
import io
import json
import os
import zipfile

import numpy as np

FIXED_TIME = (1980, 1, 1, 0, 0, 0)


def write_npz(path, arrays: dict) -> None:
    """Like np.savez_compressed, but the same arrays always give the same bytes; written whole or not at all
    (a stopped run that resumes takes a file that exists as done)."""
    partial = f"{path}.part"
    with zipfile.ZipFile(partial, "w") as archive:
        for key in sorted(arrays):
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.asanyarray(arrays[key]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=FIXED_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, buffer.getvalue(), compresslevel=6)
    os.replace(partial, path)


def text_array(value) -> np.ndarray:
    """A str or JSON-able value as a numpy unicode scalar (no pickles in the archives)."""
    return np.array(value if isinstance(value, str) else json.dumps(value, sort_keys=True))


def read_npz(path) -> dict:
    with np.load(path, allow_pickle=False) as archive:
        return {key: archive[key] for key in archive.files}
