"""`smplicit-fit edit OUTFIT --out DIR [edits]`: garments changed through their models, or the body, with a
before/after preview; outfit.json keeps the history of edits."""
import numpy as np

from smplicit_fit import render
from smplicit_fit.editing.edit import parse_edits
from smplicit_fit.garments.model import read_garment_models
from smplicit_fit.staging import staged_output

from .progress import Progress
from .repose_cmd import load_input


def add_arguments(parser):
    parser.add_argument("outfit", metavar="OUTFIT", help="an outfit folder (from fit, photos, edit or repose)")
    parser.add_argument("--out", required=True, help="output folder: the same layout as OUTFIT")
    parser.add_argument("--z", nargs="+", default=[], metavar="CLASS.PART[I]=V",
                        help="set one code value: upper.cut[0]=0.8, upper.style[2]=-1, upper[5]=0.1")
    parser.add_argument("--pca", nargs="+", default=[], metavar="CLASS:K=S",
                        help="move along PCA direction K by S standard deviations: upper:0=+2")
    parser.add_argument("--prototype", nargs="+", default=[], metavar="CLASS=NAME",
                        help="replace a garment's code by a prototype's: upper=hoodie (`smplicit-fit sample "
                        "CLASS --list` lists them)")
    parser.add_argument("--interpolate", nargs="+", default=[], metavar="CLASS=NAME:T",
                        help="move a code towards a prototype's by T (0: as it is, 1: the prototype): "
                        "upper=jacket:0.5")
    parser.add_argument("--remove", nargs="+", default=[], metavar="CLASS", help="remove garments: skirt")
    parser.add_argument("--add", nargs="+", default=[], metavar="CLASS=NAME",
                        help="add a garment: a prototype, mean or random (--seed): skirt=midi")
    parser.add_argument("--body", nargs="+", default=[], metavar="K=V",
                        help="body shape values; garments follow the new body. height=1.80 (metres, above 1) "
                        "or the model's own 0-1 values: weight=0.6")
    parser.add_argument("--models", nargs="+", metavar="PATH",
                        help="garment model files or folders, where the outfit was fitted with its own")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    progress = Progress(args.quiet)
    outfit = load_input(args.outfit, args.out)
    edits = parse_edits(args.z, args.pca, args.prototype, args.interpolate, args.remove, args.add, args.body)
    models = read_garment_models(args.models) if args.models else None
    edited = outfit.edit(edits, models=models, seed=args.seed)
    progress.say(f"edited: {edits.record() or 'no changes'}")
    # One frame for both, so that a taller body looks taller.
    (lo_a, hi_a), (lo_b, hi_b) = outfit.canonical_bounds(), edited.canonical_bounds()
    bounds = (np.minimum(lo_a, lo_b), np.maximum(hi_a, hi_b))
    before, after = outfit.preview(bounds=bounds), edited.preview(bounds=bounds)
    with staged_output(args.out, args.force) as staging:
        edited.save(staging, preview=render.contact_sheet([before, after], columns=2,
                                                          captions=["before", "after"]))
    progress.say(f"outfit: {args.out}  (before/after: {args.out}/preview.png, viewer: {args.out}/viewer.html)")
    return 0
