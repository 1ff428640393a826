"""`smplicit-fit batch INPUTS... --out DIR`: many scans (and photo sets) in one run, one outfit folder each, with
summary.csv, summary.json and index.html; stopped and started again, it goes on where it was."""
import os
import sys

from smplicit_fit.batch import BatchSettings, collect_inputs, run_batch
from smplicit_fit.batch.engines import engine_for, machine_cores
from smplicit_fit.errors import InputError
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.garment_classes import CLASSES

from .progress import Progress, _is_terminal


def add_arguments(parser):
    parser.add_argument("inputs", metavar="INPUT", nargs="+",
                        help="scan files, folders of scans, photo folders, quoted globs ('scans/**/*.ply') or a "
                             ".csv manifest (columns: input, and any of name, labels, joints, units, up, height, "
                             "masks, garments, recipe, seed)")
    parser.add_argument("--out", required=True, help="batch folder: one outfit folder per input, summary.csv, "
                        "summary.json, index.html (an existing batch folder is carried on)")
    parser.add_argument("--recipe", default="scan", help="recipe for scans: scan (default), scan-fast or a file")
    parser.add_argument("--photos-recipe", default="photos", help="recipe for photo folders (default photos)")
    parser.add_argument("--garments", help=f"garments to fit, comma separated ({','.join(CLASSES)}); "
                        "default: from each scan's labels, or found")
    parser.add_argument("--body", default="anny", help="body model: anny (default), smpl:FILE or smplx:FILE")
    parser.add_argument("--models", nargs="+", metavar="PATH", help="garment model files or folders to use instead "
                        "of the shipped ones")
    parser.add_argument("--jobs", type=int, help="worker processes on this machine (default: one per core); each "
                        "fits with cores/jobs threads")
    parser.add_argument("--cluster", metavar="URL", help="fit on a running cluster instead: dask://HOST:PORT (a "
                        "Dask scheduler) or ray://HOST:PORT (a Ray client server); needs "
                        "pip install 'smplicit-fit[cluster]' and --out on a file system every worker writes to")
    parser.add_argument("--threads", type=int, help="torch threads per fit (default: cores/jobs here, 1 on a "
                        "cluster)")
    parser.add_argument("--retry-failed", action="store_true", help="fit again the inputs that failed in an "
                        "earlier run of this batch (done ones are always kept)")
    parser.add_argument("--max-size", type=int, default=1024, help="photo folders: longer side of the working "
                        "images in pixels (default 1024)")


class BatchProgress:
    """One bar over the whole batch, and a line as each input ends (above the bar on a terminal; alone in a log)."""

    def __init__(self, progress: Progress):
        self.progress = progress
        self.bar = None

    def _line(self, text: str) -> None:
        if self.progress.quiet:
            return
        if self.bar is not None and _is_terminal(self.progress.stream):
            self.bar.write(text, file=self.progress.stream)
        else:
            self.progress.say(text)

    def __call__(self, kind, row, tally):
        if kind == "start":
            self.bar = self.progress.bar(row["total"], "batch", unit="inputs")
            self.bar.update(row["total"] - row["todo"])
            if row["total"] > row["todo"]:
                self._line(f"{row['total'] - row['todo']} of {row['total']} inputs already done or failed earlier: "
                           "kept")
        elif kind == "lost":
            self._line(f"{row['name']}: {row['error']}; fitting it again")
        else:
            what = f"done in {row['seconds']:.0f} s" if kind == "done" else f"failed: {row['error']}"
            self._line(f"{row['name']}: {what}")
            self.bar.update(1)
        if self.bar is not None:
            self.bar.set_postfix_str(f"{tally['done']} done, {tally['failed']} failed", refresh=False)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def settings_from(args) -> tuple:
    """(BatchSettings, local jobs): the batch's shared options, checked before any worker starts."""
    if args.jobs is not None and args.jobs < 1:
        raise InputError(f"--jobs {args.jobs}: use 1 or more")
    if args.threads is not None and args.threads < 1:
        raise InputError(f"--threads {args.threads}: use 1 or more")
    if args.cluster and args.jobs:
        raise InputError("--jobs is for local workers; a --cluster has its own workers")
    load_recipe(args.recipe)
    load_recipe(args.photos_recipe)
    garments = tuple(g.strip() for g in args.garments.split(",") if g.strip()) if args.garments else None
    unknown = [g for g in garments or () if g not in CLASSES]
    if unknown:
        raise InputError(f"unknown garment class(es) {', '.join(unknown)}; choose from {', '.join(CLASSES)}")
    if args.body != "anny":  # a missing or unknown body file is one line now, not one per input
        from smplicit_fit.body import load_body_model

        load_body_model(args.body)
    models = tuple(os.path.abspath(p) for p in args.models) if args.models else None
    if models:
        from smplicit_fit.garments.model import read_garment_models

        read_garment_models(models)
    jobs = args.jobs or machine_cores()
    threads = args.threads or (1 if args.cluster else max(1, machine_cores() // jobs))
    return BatchSettings(out=os.path.abspath(args.out), recipe=args.recipe, photos_recipe=args.photos_recipe,
                         garments=garments, body=args.body, models=models, seed=args.seed, threads=threads,
                         max_size=args.max_size), jobs


def run(args):
    settings, jobs = settings_from(args)
    inputs = collect_inputs(args.inputs)
    progress = Progress(args.quiet)
    bars = BatchProgress(progress)
    engines = []

    def make_engine(settings, work):
        engines.append(engine_for(args.cluster, jobs, settings, work))
        progress.say(f"batch: {len(inputs)} inputs on {engines[-1].describe}")
        return engines[-1]

    try:
        result = run_batch(inputs, settings, make_engine, retry_failed=args.retry_failed, on_event=bars)
    finally:
        bars.close()
    tally = result.counts
    print(f"batch: {tally['done']} done, {tally['failed']} failed, {tally['pending']} pending of {len(inputs)} in "
          f"{args.out} (summary.csv, index.html)")
    if tally["failed"]:
        failed = [r["name"] for r in result.rows if r["status"] == "failed"]
        print(f"smplicit-fit batch: {tally['failed']} input(s) failed ({', '.join(failed[:5])}"
              f"{', ...' if len(failed) > 5 else ''}); their errors are in summary.csv"
              f"{'' if args.retry_failed else ', and --retry-failed fits them again'}", file=sys.stderr)
        return 1
    return 0
