"""Progress display for long work: redrawn bars on a terminal; where stderr is not one (a log file, a pipe) one line
per bar as it ends, with its count and time, since a file keeps every redraw as another line; nothing with --quiet."""
import sys
import time

from tqdm import tqdm


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


class LineBar:
    """A tqdm bar's stand-in for logs: takes the same calls the commands make (update, n =, set_postfix_str,
    refresh, close, with) and writes `DESC: N UNIT, T s (POSTFIX)` once, at close; `N/TOTAL` when cut short. T runs
    to the last update or refresh: fit_cmd closes a stage's bar only when the next stage first reports."""

    def __init__(self, total, desc, unit, stream, started=None):
        self.total, self.desc, self.unit, self.stream = total, desc, unit, stream
        self.n = 0
        self.postfix = ""
        self.start_t = time.time() if started is None else started
        self.last_t = None
        self.closed = False

    def update(self, n=1):
        self.n += n
        self.last_t = time.time()

    def set_postfix_str(self, s="", refresh=True):
        self.postfix = str(s)

    def refresh(self):
        self.last_t = time.time()

    def close(self):
        if self.closed:
            return
        self.closed = True
        count = f"{self.n}" if self.total is None or self.n >= self.total else f"{self.n}/{self.total}"
        end = time.time() if self.last_t is None else self.last_t
        done = f"{count} {self.unit}, " if self.total else ""  # a total of 0: work that is not counted in steps
        line = f"{self.desc}: {done}{end - self.start_t:.1f} s"
        print(line + (f" ({self.postfix})" if self.postfix else ""), file=self.stream, flush=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Progress:
    """stream: where bars and messages go (default: sys.stderr as it is at each call, so redirection is seen)."""

    def __init__(self, quiet: bool = False, stream=None):
        self.quiet = quiet
        self._stream = stream

    @property
    def stream(self):
        return sys.stderr if self._stream is None else self._stream

    def bar(self, total, desc, unit="it", started=None):
        """A bar for `total` steps: tqdm on a terminal, else a LineBar. started: a time.time() at which the work
        began, when that was before the bar could be made (a stage that reports only at its end)."""
        stream = self.stream
        if not self.quiet and not _is_terminal(stream):
            return LineBar(total, desc, unit, stream, started)
        bar = tqdm(total=total, desc=desc, unit=unit, disable=self.quiet, file=stream, dynamic_ncols=True, leave=True)
        if started is not None and not self.quiet:
            bar.start_t = started
        return bar

    def say(self, message: str) -> None:
        if not self.quiet:
            print(message, file=self.stream, flush=True)


class StageBars:
    """One bar per fitting stage, from a fit's progress callback (stage name, iteration, iterations, loss or
    None): a stage's bar opens when it first reports and closes when the next stage does (or at close())."""

    def __init__(self, progress: Progress):
        self.progress = progress
        self.bars = {}
        self.last_report = time.time()  # a stage began when the one before it last reported

    def __call__(self, stage, iteration, iterations, loss):
        if stage not in self.bars:
            self.close()
            self.bars[stage] = self.progress.bar(iterations, stage, unit="it", started=self.last_report)
        bar = self.bars[stage]
        bar.n = iteration
        if loss is not None:  # stages that run no optimiser report no loss
            bar.set_postfix_str(f"loss {loss:.4g}", refresh=False)
        bar.refresh()
        self.last_report = time.time()

    def step(self, name, seconds):
        """A step timed elsewhere (a reconstruction step): its one line."""
        self.close()
        with self.progress.bar(0, name, started=time.time() - seconds):
            pass
        self.last_report = time.time()

    def close(self):
        for bar in self.bars.values():
            bar.close()
