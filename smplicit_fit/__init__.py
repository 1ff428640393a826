"""smplicit-fit: a body plus separate, editable garment meshes from 3D scans of dressed people.

Built on the method of SMPLicit (Corona et al., CVPR 2021) with the free Anny body model by default.

    from smplicit_fit import fit_scan, Outfit
    outfit = fit_scan("scan.ply")        # -> Outfit: body and garments in the scan's frame and units
    outfit.save("outfit/")               # into an existing empty folder
    again = Outfit.load("outfit/")
    again.repose("walk").save("walking/")                          # a pose name or a pose file
    again.edit(prototype={"upper": "hoodie"}, body={"height": 1.80}).save("edited/")
    fit_photos("shoot/", height=1.75).save("outfit/")   # photos -> cameras, person surface, outfit

The names below are imported when first used, so that `import smplicit_fit` (and the command line's
--help) stays quick: torch and open3d load with the first fit.
"""
import importlib

__version__ = "0.1.0"

_PUBLIC = {
    "fit_scan": "smplicit_fit.fitting.fit",  # scan file or Scan -> Outfit
    "fit_photos": "smplicit_fit.fitting.fit_photos",  # folder of photos -> PhotoFit (outfit, cameras, surface)
    "read_scan": "smplicit_fit.scans",  # mesh or point cloud file -> Scan (canonical frame, metres, y up)
    "Outfit": "smplicit_fit.outfit",  # a fit's body and garments; save, load, repose, edit
    "Edits": "smplicit_fit.editing.edit",  # what `Outfit.edit` changes: codes, prototypes, garments, body
    "load_body_model": "smplicit_fit.body",  # 'anny' or 'smpl:/path' -> BodyModel
}
__all__ = ["__version__", *_PUBLIC]


def __getattr__(name):
    if name in _PUBLIC:
        value = getattr(importlib.import_module(_PUBLIC[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'smplicit_fit' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
