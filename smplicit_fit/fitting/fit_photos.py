"""fit_photos: from a folder of photos of a standing, dressed person to the same outfit a scan gives, plus
the cameras (sfm/), the person surface it was fitted to (scan.ply) and the person masks (masks/).

The photos become a coloured person surface in the world frame (metres, z up, floor z = 0), which is then
fitted as a scan is (`fit_scan`), with the joints triangulated from the photos and the multi-view
silhouette term of the photos recipe over the registered views (paper Eq. 6)."""
import os
import tempfile
from dataclasses import dataclass

import numpy as np
from PIL import Image

from ..outfit import Outfit
from ..photogrammetry.reconstruct import PhotoScan, ReconstructionOptions, reconstruct_person, write_sfm_model
from ..photogrammetry.silhouette import Silhouettes
from ..scans import read_scan, write_scan_ply
from .fit import fit_scan


@dataclass
class PhotoFit:
    """The outfit fitted to a photo set and the reconstruction it came from; `save(folder)` writes both."""

    outfit: Outfit
    photo_scan: PhotoScan

    def save(self, folder: str) -> None:
        photo_scan = self.photo_scan
        self.outfit.save(folder, preview_scan=(photo_scan.vertices, photo_scan.faces, self.outfit.labels))
        write_scan_ply(os.path.join(folder, "scan.ply"), photo_scan.vertices, photo_scan.faces,
                       labels=self.outfit.labels, colors=photo_scan.colours)
        write_sfm_model(photo_scan, os.path.join(folder, "sfm"))
        os.makedirs(os.path.join(folder, "masks"), exist_ok=True)
        for photo, mask in zip(photo_scan.photos, photo_scan.masks):
            stem = os.path.splitext(photo.name)[0]
            Image.fromarray((mask * 255).astype(np.uint8)).save(os.path.join(folder, "masks", f"{stem}.png"))


def fit_photos(folder, *, masks=None, height=None, recipe="photos", max_size: int = 1024, jobs: int = 2,
               seed: int = 0, garments=None, body_spec: str = "anny", progress=None, on_step=None,
               models=None) -> PhotoFit:
    """Fit body and garments to the photos in `folder` (JPEG/PNG, any order and names).

    masks: a folder of person masks with the photos' stems (default: found by the bundled detector);
    height: the subject's height in metres (the only source of true scale; default: 1.70 m, noted);
    max_size: the longer side of the working images in pixels; jobs: threads for structure from motion;
    progress: as fit_scan's; on_step(name, seconds) after each reconstruction step.
    Bad photo sets (too few, unreadable, unregistered, no person, two scenes) raise a one-line InputError."""
    options = ReconstructionOptions(masks=masks, height=height, max_size=max_size, jobs=jobs, seed=seed)
    with tempfile.TemporaryDirectory(prefix="smplicit-photos-") as work_dir:
        photo_scan = reconstruct_person(folder, work_dir, options, on_step)
        path = os.path.join(work_dir, "scan.ply")
        write_scan_ply(path, photo_scan.vertices, photo_scan.faces, colors=photo_scan.colours)
        scan = read_scan(path, up="+z", units="m", seed=seed)
    scan.source = os.path.abspath(folder)
    scan.notes = photo_scan.notes + scan.notes
    silhouettes = Silhouettes.from_views(photo_scan.views, photo_scan.masks, scan.to_source)
    outfit = fit_scan(scan=scan, recipe=recipe, garments=garments, joints=photo_scan.joints or None, seed=seed,
                      body_spec=body_spec, progress=progress, models=models, silhouettes=silhouettes)
    outfit.info["photos"] = {**photo_scan.summary, "seconds": {k: round(v, 2) for k, v in photo_scan.seconds.items()}}
    return PhotoFit(outfit, photo_scan)
