"""`smplicit-fit SCAN --out DIR`: fit a body and a separate mesh for every garment to a 3D scan."""
import os

from smplicit_fit.errors import InputError
from smplicit_fit.fitting.fit import fit_scan
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments.model import read_garment_models
from smplicit_fit.scans import read_scan
from smplicit_fit.staging import check_output_folder, staged_output

from .progress import Progress, StageBars


def add_arguments(parser):
    parser.add_argument("scan", metavar="SCAN",
                        help="scan file: a .ply, .obj, .off or .stl mesh, or a .ply, .obj or .off point cloud "
                        "(any units, any up axis)")
    parser.add_argument("--out", required=True, help="outfit folder to write")
    parser.add_argument("--recipe", default="scan",
                        help="scan (default), scan-fast, a recipe file, or an outfit.json (or its folder) to fit again")
    parser.add_argument("--garments",
                        help=f"garments to fit, comma separated ({','.join(CLASSES)}); "
                             "default: from the labels, or found")
    parser.add_argument("--labels",
                        help="per-vertex labels file (.npy or .txt): "
                             "0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair")
    parser.add_argument("--joints", help="JSON of named 3D joints in the scan's frame, e.g. {\"left_knee\": [x, y, z]}")
    parser.add_argument("--up", choices=("+x", "-x", "+y", "-y", "+z", "-z"),
                        help="the scan's up axis (default: detected)")
    parser.add_argument("--units", choices=("m", "cm", "mm"), help="the scan's units (default: detected)")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--models", nargs="+", metavar="PATH",
                        help="garment model files or `smplicit-fit train` folders to use "
                        "instead of the shipped ones (needed for a body other than Anny)")
    parser.add_argument("--device", default="cpu", choices=("cpu", "cuda"),
                        help="cpu (the only one the fitter uses so far)")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    check_output_folder(args.out, args.force)
    if args.device == "cuda":
        # Not yet: the fit is a sequence of small batches that the CPU does well; say so rather than ignore it.
        raise InputError("--device cuda: the scan fitter runs on the CPU only in this version; leave --device out")
    recipe = load_recipe(args.recipe)
    models = read_garment_models(args.models) if args.models else None
    garments = [g.strip() for g in args.garments.split(",") if g.strip()] if args.garments else None
    progress = Progress(args.quiet)
    scan = read_scan(args.scan, labels=args.labels, up=args.up, units=args.units, seed=args.seed)
    bars = StageBars(progress)
    with staged_output(args.out, args.force) as staging:
        outfit = fit_scan(scan=scan, recipe=recipe, garments=garments, joints=args.joints, seed=args.seed,
                          body_spec=args.body, progress=bars, models=models)
        bars.close()
        outfit.save(staging, preview_scan=(scan.in_source_frame(scan.points), scan.faces, outfit.labels))
    say_outfit(progress, outfit, args.out)
    return 0


def say_outfit(progress, outfit, out: str) -> None:
    """The notes, each garment's distances and where the outfit is."""
    for note in outfit.info.get("notes", []):
        progress.say(f"note: {note}")
    for garment in outfit.garments:
        m = garment.metrics
        progress.say(f"{garment.cls:6s} scan->garment {m['scan_to_garment_mm']:.1f} mm, "
                     f"garment->scan {m['garment_to_scan_mm']:.1f} mm")
    print(f"outfit: {os.path.abspath(out)}  (preview: {os.path.join(out, 'preview.png')}, "
          f"{outfit.info['seconds']:.0f} s)")
