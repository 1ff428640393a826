"""`smplicit-fit bench`: a Sizer-style benchmark with baselines measured in the same run."""
import os

from smplicit_fit.bench.run import make_data, run_bench
from smplicit_fit.bench.sizer import list_sizer_scans
from smplicit_fit.errors import InputError
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.staging import staged_output

from .progress import Progress


def add_arguments(parser):
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--make", type=int, metavar="N",
                        help="make N Sizer-like wardrobe scans with ground truth, then score them")
    source.add_argument("--data",
                        help="a folder of scans in the project's layout (scan_*/scan.ply, truth.npz, outfit.json)")
    source.add_argument("--sizer", help="a folder in the SIZER dataset's own layout")
    parser.add_argument("--out", required=True, help="report folder: report.md, report.json, PNG charts, contact sheet")
    parser.add_argument("--jobs", type=int, default=1, help="scans fitted in parallel processes (default 1)")
    parser.add_argument("--recipe", default="scan", help="recipe of the 'smplicit-fit' rows (default: scan)")
    parser.add_argument("--fast-recipe", default="scan-fast",
                        help="recipe of the 'smplicit-fit fast' rows (default: scan-fast)")
    parser.add_argument("--force", action="store_true", help="replace an existing --out folder")


def run(args):
    progress = Progress(args.quiet)
    if args.make is not None and args.make < 1:
        raise InputError("--make needs at least one scan")
    if args.jobs < 1:
        raise InputError("--jobs must be at least 1")
    load_recipe(args.recipe), load_recipe(args.fast_recipe)  # bad recipes fail here, before any work
    with staged_output(args.out, args.force) as staging:
        if args.make:
            with progress.bar(args.make, "making scans", unit="scan") as bar:
                folders = make_data(os.path.join(staging, "data"), args.make, args.seed, args.jobs,
                                    on_progress=bar.update)
            kind, data = "project", f"made with --make {args.make} --seed {args.seed}"
        elif args.data:
            folders = sorted(os.path.join(args.data, d) for d in os.listdir(args.data)
                             if os.path.isfile(os.path.join(args.data, d, "scan.ply")))
            if not folders:
                raise InputError(f"--data: no scan folders (scan_*/scan.ply) in {args.data}")
            kind, data = "project", f"read from {args.data}"
        else:
            folders = list_sizer_scans(args.sizer)
            kind, data = "sizer", f"SIZER layout from {args.sizer}"
        with progress.bar(len(folders), "fitting and scoring", unit="scan") as bar:
            report = run_bench(staging, folders, kind, args.jobs, on_progress=bar.update,
                               settings={"data": data, "seed": args.seed}, recipes=(args.recipe, args.fast_recipe))
    summary = report["summary"]["smplicit-fit"]
    progress.say(f"report: {os.path.join(args.out, 'report.md')} (median {summary['seconds_median']:.0f} s per scan)")
    return 0
