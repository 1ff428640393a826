"""Reading a folder of photos: EXIF orientation applied, EXIF focal length as the prior, downscaled to a
working size. Every later step (features, masks, carving, colours) sees the same working images, so one
camera model in working pixels serves them all."""
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageOps, UnidentifiedImageError

from ..errors import InputError

PHOTO_EXTENSIONS = (".jpg", ".jpeg", ".png")
MIN_PHOTOS = 3
FULL_FRAME_DIAGONAL_MM = 43.27  # a 36 x 24 mm frame: what a 35 mm-equivalent focal length refers to
EXIF_IFD = 0x8769
EXIF_FOCAL_LENGTH = 0x920A
EXIF_FOCAL_35MM = 0xA405
EXIF_MAKE, EXIF_MODEL = 0x010F, 0x0110


@dataclass
class Photo:
    """One photo at working size.

    name: the file name (unique in the set); image (H, W, 3) uint8 RGB, upright; focal_px: the EXIF focal
    length in working pixels, or None; camera_key: (make, model, focal) of the phone that took it, so that
    photos sharing it share one camera; scale: working size / file size; file_size: (width, height) of the
    upright photo as the file holds it.
    """

    name: str
    image: np.ndarray
    focal_px: float | None
    camera_key: tuple
    scale: float
    file_size: tuple

    @property
    def size(self) -> tuple:
        """(width, height) in working pixels."""
        return self.image.shape[1], self.image.shape[0]


def photo_files(folder) -> list[Path]:
    """The photos of a folder (JPEG, PNG; not recursive), sorted by name; a one-line error if there are none."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: no such folder of photos")
    files = sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in PHOTO_EXTENSIONS)
    if not files:
        raise InputError(f"{folder}: no photos (JPEG or PNG files) in this folder")
    if len(files) < MIN_PHOTOS:
        raise InputError(f"{folder}: {len(files)} photo(s); structure from motion needs at least {MIN_PHOTOS}, "
                         "and 20-40 taken walking round the person work best")
    return files


def read_photos(folder, max_size: int = 1024) -> list[Photo]:
    """Every photo of `folder`, upright, its longer side at most `max_size` pixels (never enlarged)."""
    if max_size < 256:
        raise InputError(f"--max-size {max_size}: use at least 256 pixels")
    return [read_photo(path, max_size) for path in photo_files(folder)]


def read_photo(path: Path, max_size: int) -> Photo:
    try:
        with Image.open(path) as opened:
            exif = opened.getexif()
            upright = ImageOps.exif_transpose(opened).convert("RGB")
    except (UnidentifiedImageError, OSError, SyntaxError) as error:
        raise InputError(f"{path}: not a readable image ({error.__class__.__name__})") from None
    width, height = upright.size
    scale = min(1.0, max_size / max(width, height))
    if scale < 1.0:
        upright = upright.resize((round(width * scale), round(height * scale)), Image.Resampling.LANCZOS)
    focal_35mm, focal_mm = _exif_focal(exif)
    focal_px = None
    if focal_35mm:  # rotation does not change the diagonal, so the upright image's diagonal serves
        focal_px = focal_35mm / FULL_FRAME_DIAGONAL_MM * float(np.hypot(*upright.size))
    key = (str(exif.get(EXIF_MAKE, "")).strip(), str(exif.get(EXIF_MODEL, "")).strip(), focal_35mm or focal_mm,
           upright.size)
    return Photo(path.name, np.asarray(upright), focal_px, key, scale, (width, height))


def _exif_focal(exif) -> tuple:
    """(35 mm-equivalent focal length, focal length in mm) from EXIF, each None where absent."""
    try:
        ifd = exif.get_ifd(EXIF_IFD)
    except (KeyError, ValueError, TypeError):
        return None, None
    focal_35mm = ifd.get(EXIF_FOCAL_35MM)
    focal_mm = ifd.get(EXIF_FOCAL_LENGTH)
    focal_35mm = float(focal_35mm) if focal_35mm else None
    focal_mm = float(focal_mm) if focal_mm else None
    return focal_35mm, focal_mm
