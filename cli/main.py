"""Entry point: `smplicit-fit COMMAND ...`; `smplicit-fit SCAN --out DIR` is short for `smplicit-fit fit SCAN ...`."""
import argparse
import contextlib
import importlib
import signal
import sys

from smplicit_fit import __version__
from smplicit_fit.errors import InputError

# name -> (module of this package, one-line help)
COMMANDS = {
    "fit": (".fit_cmd", "fit a body and separate garment meshes to a 3D scan (the main job)"),
    "batch": (".batch_cmd", "many scans or photo sets, an outfit each: resumable, local workers or Dask/Ray"),
    "photos": (".photos_cmd", "photo set -> cameras -> scan -> fit (photogrammetry to avatar)"),
    "bench": (".bench_cmd", "Sizer-style benchmark: make or read scans, fit, score against baselines, report"),
    "sample": (".sample_cmd", "generate a garment from the garment model (prototype, latent code, PCA edits)"),
    "edit": (".edit_cmd", "change an outfit's garments (codes, prototypes, add, remove) or body; before/after"),
    "repose": (".repose_cmd", "pose a fitted outfit (body and garments) anew: t-pose, walk, sit or a pose file"),
    "train": (".train_cmd", "train a garment model on the synthetic wardrobe"),
    "wardrobe": (".wardrobe_cmd", "synthesize procedural garments and labelled scans"),
    "body": (".body_cmd", "write the body model alone (shape, pose, preview)"),
}


class Terminated(BaseException):
    """SIGTERM (a `timeout`, a job scheduler) as an exception, so that staged outputs are removed on the way
    out as they are on Ctrl-C; the default action would end the process with the hidden folder left behind."""


def _raise_terminated(signum, frame):
    raise Terminated()


@contextlib.contextmanager
def _sigterm_raises():
    """SIGTERM raises Terminated inside the block; the previous handler after (main() may run in a test)."""
    try:
        previous = signal.signal(signal.SIGTERM, _raise_terminated)
    except ValueError:  # not the main thread: signals cannot be handled here
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number")
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is negative; seeds are 0 or more")
    return value


def _common(parser):
    parser.add_argument("--seed", type=_seed, default=0, help="seed of every random step (0 or more; default 0)")
    parser.add_argument("--quiet", action="store_true", help="no progress display")


def build_parser(command: str | None = None):
    """The parser, with the arguments of `command` alone: a command's module brings in its whole stack (torch,
    open3d, the fitting code: 6-10 s), so the other commands only list their summaries."""
    parser = argparse.ArgumentParser(
        prog="smplicit-fit",
        description="Fit a body plus separate, editable garment meshes to 3D scans of dressed people "
        "(SMPLicit method; Anny body by default). `smplicit-fit SCAN --out DIR` runs `fit`.",
    )
    parser.add_argument("--version", action="version", version=f"smplicit-fit {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module, summary) in COMMANDS.items():
        p = sub.add_parser(name, help=summary, description=summary)
        _common(p)
        if name == command:
            importlib.import_module(module, __package__).add_arguments(p)
    return parser


def _normalise_argv(argv):
    if argv and argv[0] not in COMMANDS and not argv[0].startswith("-"):
        return ["fit"] + argv
    return argv


def _what_was_kept(command: str) -> str:
    if command == "train":  # its --out is a work folder that keeps checkpoints by design
        return "the same command resumes from the last checkpoint in --out"
    if command == "batch":  # each outfit is whole or absent, and the summary says which
        return "the outfits finished so far are kept (summary.csv says which); the same command goes on from there"
    return "nothing was written"


def main(argv=None) -> int:
    argv = _normalise_argv(list(sys.argv[1:] if argv is None else argv))
    parser = build_parser(argv[0] if argv and argv[0] in COMMANDS else None)
    if not argv:
        parser.print_help()
        return 2
    args = parser.parse_args(argv)
    module, _ = COMMANDS[args.command]
    try:
        with _sigterm_raises():
            return int(importlib.import_module(module, __package__).run(args) or 0)
    except InputError as error:
        print(f"smplicit-fit {args.command}: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"smplicit-fit {args.command}: interrupted; {_what_was_kept(args.command)}", file=sys.stderr)
        return 130
    except Terminated:
        print(f"smplicit-fit {args.command}: terminated; {_what_was_kept(args.command)}", file=sys.stderr)
        return 143


if __name__ == "__main__":
    sys.exit(main())
