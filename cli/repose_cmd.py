"""`smplicit-fit repose OUTFIT --pose NAME|POSE.json --out DIR`: the outfit's body and garments in a new pose."""
import os

from smplicit_fit.body.poses import POSE_NAMES
from smplicit_fit.errors import InputError
from smplicit_fit.outfit import Outfit
from smplicit_fit.staging import staged_output

from .progress import Progress


def add_arguments(parser):
    parser.add_argument("outfit", metavar="OUTFIT", help="an outfit folder (from fit, photos, edit or repose)")
    parser.add_argument("--pose", required=True,
                        help=f"{', '.join(POSE_NAMES)}, or a pose file (JSON of named joint rotations; "
                        "docs/poses.md)")
    parser.add_argument("--out", required=True, help="output folder: the same layout as OUTFIT")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def same_folder(a: str, b: str) -> bool:
    return os.path.exists(b) and os.path.samefile(a, b)


def load_input(path: str, out: str) -> Outfit:
    """The outfit at `path`, refusing an --out that is the input itself (it is never written to)."""
    if not os.path.isdir(path):
        raise InputError(f"{path} is not a folder; give an outfit folder (the --out of fit, photos, edit)")
    if same_folder(path, out):
        raise InputError("--out is the input outfit; choose another folder (the input is never changed)")
    return Outfit.load(path)


def run(args):
    progress = Progress(args.quiet)
    outfit = load_input(args.outfit, args.out)
    reposed = outfit.repose(args.pose)
    progress.say(f"posed the body and {len(outfit.garments)} garment(s): {args.pose}")
    with staged_output(args.out, args.force) as staging:
        reposed.save(staging)
    progress.say(f"outfit: {args.out}  (preview: {args.out}/preview.png, viewer: {args.out}/viewer.html)")
    return 0
