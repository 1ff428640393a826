"""Faulty work functions for the batch tests, importable by the batch's spawned worker processes."""
import builtins
import errno
import os

from smplicit_fit.batch.work import fit_input

FULL_DISK_FOR = "SMPLICIT_FIT_TEST_FULL_DISK_FOR"  # the name of the input whose outfit finds the disk full


def fit_input_on_a_full_disk(item, settings):
    """fit_input, except that writing any file of the named input's outfit fails as on a full disk (ENOSPC), as
    a file system that fills up during the batch would make it fail."""
    if item.name != os.environ.get(FULL_DISK_FOR):
        return fit_input(item, settings)
    real_open = builtins.open
    staging_mark = f".{item.name}.partial-"

    def open_on_a_full_disk(file, mode="r", *args, **kwargs):
        if staging_mark in str(file) and any(m in mode for m in "wax+"):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(file))
        return real_open(file, mode, *args, **kwargs)

    builtins.open = open_on_a_full_disk
    try:
        return fit_input(item, settings)
    finally:
        builtins.open = real_open
