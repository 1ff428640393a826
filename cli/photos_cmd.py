"""`smplicit-fit photos DIR --out OUTFIT`: photos of a standing, dressed person -> cameras -> person surface ->
the same outfit a scan gives, plus sfm/ (the cameras, a COLMAP text model), scan.ply and masks/."""
import os

from smplicit_fit.errors import InputError
from smplicit_fit.fitting.fit_photos import fit_photos
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments.model import read_garment_models
from smplicit_fit.staging import check_output_folder, staged_output

from .fit_cmd import say_outfit
from .progress import Progress, StageBars


def add_arguments(parser):
    parser.add_argument("photos", metavar="DIR", help="folder of JPEG or PNG photos, any order and names (20-40 "
                        "taken walking round the person work best)")
    parser.add_argument("--out", required=True, help="outfit folder to write")
    parser.add_argument("--masks", help="folder of person masks (white = person), one per photo with its stem "
                        "(default: found by the bundled person detector)")
    parser.add_argument("--height", type=float, help="the subject's height in metres: the only source of true "
                        "scale (default: 1.70 m is assumed, and noted)")
    parser.add_argument("--recipe", default="photos", help="photos (default), scan, scan-fast or a recipe file")
    parser.add_argument("--max-size", type=int, default=1024,
                        help="longer side of the working images in pixels (default 1024)")
    parser.add_argument("--jobs", type=int, default=2, help="threads for feature matching (default 2)")
    parser.add_argument("--garments", help=f"garments to fit, comma separated ({','.join(CLASSES)}); default: found")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--models", nargs="+", metavar="PATH", help="garment model files to use instead of the "
                        "shipped ones")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    check_output_folder(args.out, args.force)
    if args.jobs < 1:
        raise InputError(f"--jobs {args.jobs}: use 1 or more")
    recipe = load_recipe(args.recipe)
    models = read_garment_models(args.models) if args.models else None
    garments = [g.strip() for g in args.garments.split(",") if g.strip()] if args.garments else None
    progress = Progress(args.quiet)
    bars = StageBars(progress)
    with staged_output(args.out, args.force) as staging:
        result = fit_photos(args.photos, masks=args.masks, height=args.height, recipe=recipe, max_size=args.max_size,
                            jobs=args.jobs, seed=args.seed, garments=garments, body_spec=args.body, progress=bars,
                            on_step=bars.step, models=models)
        bars.close()
        result.save(staging)
    summary = result.outfit.info["photos"]
    progress.say(f"cameras: {summary['registered']} of {summary['photos']} photos registered, mean reprojection "
                 f"error {summary['mean_reprojection_px']:.2f} px; model in {os.path.join(args.out, 'sfm')}")
    say_outfit(progress, result.outfit, args.out)
    return 0
