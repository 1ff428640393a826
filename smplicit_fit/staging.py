"""Output folders that are either complete or absent: written in a temporary sibling, renamed at the end (every
command's --out, and each outfit of a batch)."""
import contextlib
import os
import shutil
import tempfile

from smplicit_fit.errors import InputError


def check_output_folder(path: str, force: bool) -> None:
    """Refuse an existing output before any work starts, so a long run does not fail at its end."""
    if os.path.exists(path) and not force:
        raise InputError(f"{path} already exists; choose another --out or pass --force to replace it")
    if os.path.exists(path) and not os.path.isdir(path):
        raise InputError(f"{path} exists and is not a folder")


@contextlib.contextmanager
def staged_output(path: str, force: bool = False):
    """Yield a temporary folder; on success it replaces `path`, on any failure (or Ctrl-C) it is removed."""
    check_output_folder(path, force)
    parent = os.path.dirname(os.path.abspath(path))
    os.makedirs(parent, exist_ok=True)
    staging = tempfile.mkdtemp(prefix=f".{os.path.basename(os.path.abspath(path))}.partial-", dir=parent)
    try:
        yield staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    old = None
    if os.path.exists(path):
        old = tempfile.mkdtemp(prefix=f".{os.path.basename(os.path.abspath(path))}.old-", dir=parent)
        os.rmdir(old)
        os.rename(path, old)
    os.rename(staging, path)
    if old:
        shutil.rmtree(old, ignore_errors=True)
