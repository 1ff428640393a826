"""Where a batch's inputs are fitted: worker processes on this machine (--jobs N), or the workers of a Dask or Ray
cluster (--cluster). All three take the same calls from the batch's one loop (`run.run_batch`): submit an input,
wait for any to end, read its outcome, and say when a worker died under it (WorkerLost)."""
import concurrent.futures
import contextlib
import multiprocessing
import os
import signal
import time
import uuid
from concurrent.futures.process import BrokenProcessPool

from ..errors import InputError
from .work import BatchSettings, warm_up

CLUSTER_EXTRA = "pip install 'smplicit-fit[cluster]'"


class WorkerLost(Exception):
    """The process fitting an input died (killed, out of memory) before it could say how the input ended."""


def machine_cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def _children(pid: int) -> list:
    """The process ids of a process's children (Linux's /proc; none elsewhere)."""
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
    except OSError:  # gone already, or no /proc
        return []
    found = []
    for task in tasks:
        with contextlib.suppress(OSError), open(f"/proc/{pid}/task/{task}/children") as handle:
            found += [int(child) for child in handle.read().split()]
    return found


def _start_local_worker(settings: BatchSettings) -> None:
    # Ctrl-C reaches the whole process group: the batch's own process decides and stops its workers, so a worker
    # must not die on it half-way through writing (and print a traceback).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        warm_up(settings)
    except Exception:  # a worker whose initialiser raised would break the pool; each fit says what is wrong
        pass


class LocalEngine:
    """`jobs` worker processes on this machine, each started once (imports, body model, garment networks) and
    fitting many inputs. A worker that dies breaks the pool: every input in flight is reported lost, and
    `recover` starts a new pool."""

    retries_lost = False  # the batch's loop decides whether a lost input runs again

    def __init__(self, jobs: int, settings: BatchSettings, work):
        self.jobs, self.settings, self.work = jobs, settings, work
        self.slots = jobs
        self.describe = f"{jobs} local worker{'s' if jobs > 1 else ''}, {settings.threads} thread(s) each"
        self._pool = self._new_pool()

    def _new_pool(self):
        return concurrent.futures.ProcessPoolExecutor(max_workers=self.jobs,
                                                      mp_context=multiprocessing.get_context("spawn"),
                                                      initializer=_start_local_worker, initargs=(self.settings,))

    def submit(self, item):
        return self._pool.submit(self.work, item, self.settings)

    def wait(self, handles, timeout: float) -> set:
        done, _ = concurrent.futures.wait(list(handles), timeout=timeout,
                                          return_when=concurrent.futures.FIRST_COMPLETED)
        return done

    def outcome(self, handle) -> dict:
        try:
            return handle.result()
        except BrokenProcessPool as error:
            raise WorkerLost("its worker process died") from error

    def recover(self) -> None:
        """A fresh pool after a worker died; the old one's processes are gone or are stopped here."""
        self.close(cancel=True)
        self._pool = self._new_pool()

    def close(self, cancel: bool = False) -> None:
        """Stop the workers; cancel: now, killing inputs in flight (their staged folders are swept by the
        batch), else when they are idle."""
        pool = self._pool
        if cancel:
            # The executor has no way to stop a running task: its worker processes (a private dict of pid ->
            # Process, stable since Python 3.3) are killed.
            for process in list(getattr(pool, "_processes", {}).values()):
                if process.is_alive():
                    for child in _children(process.pid):  # a fit's forked half (fitting.parallel) first
                        with contextlib.suppress(OSError):
                            os.kill(child, signal.SIGKILL)
                    process.kill()
        pool.shutdown(wait=True, cancel_futures=True)


def _cluster_address(url: str, scheme: str) -> str:
    rest = url[len(scheme) + 3:]
    if not rest or "/" in rest.strip("/"):
        raise InputError(f"--cluster {url}: give {scheme}://HOST:PORT")
    return rest.strip("/")


class DaskEngine:
    """The workers of a running Dask distributed cluster (`dask scheduler`, `dask worker --nthreads 1`). Dask
    runs again, on another worker, an input whose worker died, up to the scheduler's allowed failures (3 by
    default); only then is it lost. The batch folder must be on a file system that every worker writes to."""

    retries_lost = True

    def __init__(self, url: str, settings: BatchSettings, work, client=None):
        try:
            from distributed import Client
        except ImportError:
            raise InputError(f"--cluster {url}: Dask distributed is not installed; {CLUSTER_EXTRA}")
        self.settings, self.work = settings, work
        if client is None:
            address = "tcp://" + _cluster_address(url, "dask")
            try:
                client = Client(address, timeout="20s")
            except (OSError, TimeoutError) as error:
                raise InputError(f"--cluster {url}: cannot reach a Dask scheduler at {address} ({error})")
        self.client = client
        threads = sum(client.nthreads().values())
        self.slots = max(2, 2 * threads)  # a queue as deep as the cluster is wide keeps every worker busy
        self.describe = f"Dask cluster {client.scheduler.address}, {len(client.nthreads())} workers"
        self._running = set()

    def submit(self, item):
        future = self.client.submit(self.work, item, self.settings, pure=False,
                                    key=f"smplicit-fit-{item.name}-{uuid.uuid4().hex[:8]}")
        self._running.add(future)
        return future

    def wait(self, handles, timeout: float) -> set:
        from distributed import wait

        try:
            done, _ = wait(list(handles), timeout=timeout, return_when="FIRST_COMPLETED")
        except TimeoutError:
            return set()
        return set(done)

    def outcome(self, handle) -> dict:
        from distributed import KilledWorker

        self._running.discard(handle)
        try:
            return handle.result()
        except KilledWorker as error:
            raise WorkerLost(f"every Dask worker that ran it died ({error})") from error

    def recover(self) -> None:
        pass

    def close(self, cancel: bool = False) -> None:
        """Cancel what has not started; what runs on a worker runs to its end (its outfit still appears whole,
        and the next run of the batch counts it)."""
        if cancel and self._running:
            self.client.cancel(list(self._running), force=True)
        self.client.close()


class RayEngine:
    """The workers of a Ray cluster: `ray://HOST:PORT` (the Ray client), or a local Ray started here when
    `url` is None. Ray runs again an input whose worker died, up to MAX_RETRIES times."""

    retries_lost = True
    MAX_RETRIES = 2
    CONNECT_TRIES = 3
    CONNECT_WAIT = 2.0  # seconds between two tries to connect

    def __init__(self, url: str | None, settings: BatchSettings, work, local_cpus: int | None = None):
        try:
            import ray
        except ImportError:
            raise InputError(f"--cluster {url}: Ray is not installed; {CLUSTER_EXTRA}")
        self.ray, self.settings = ray, settings
        try:
            if url is None:
                ray.init(num_cpus=local_cpus, include_dashboard=False, logging_level="ERROR", log_to_driver=False)
            else:
                _cluster_address(url, "ray")
                self._connect(url)
        except (ConnectionError, RuntimeError, TimeoutError, ValueError) as error:
            raise InputError(f"--cluster {url}: cannot start or reach Ray ({str(error).splitlines()[0]})")
        self.remote = ray.remote(num_cpus=1, max_retries=self.MAX_RETRIES)(work)
        self.slots = max(2, 2 * int(ray.cluster_resources().get("CPU", 1)))
        self.describe = f"Ray cluster {url or '(local)'}, {int(ray.cluster_resources().get('CPU', 1))} CPUs"
        self._running = set()

    def _connect(self, url: str):
        """Ray's client, connected to `url`. A busy head can fail a client's first connection: its client
        server starts one server process per client, and gives up ("Initialization failure from server") if
        that process is slow to come up. So that refusal, and only it, is tried again, CONNECT_TRIES times in
        all (an address with no cluster behind it fails after Ray's own tries, as before)."""
        for attempt in range(self.CONNECT_TRIES):
            try:
                self.ray.init(address=url, logging_level="ERROR", log_to_driver=False)
                return
            except ConnectionAbortedError:  # Ray's client: "Initialization failure from server"
                self.ray.shutdown()
                if attempt + 1 == self.CONNECT_TRIES:
                    raise
                time.sleep(self.CONNECT_WAIT)

    def submit(self, item):
        reference = self.remote.remote(item, self.settings)
        self._running.add(reference)
        return reference

    def wait(self, handles, timeout: float) -> set:
        ready, _ = self.ray.wait(list(handles), num_returns=1, timeout=timeout)
        return set(ready)

    def outcome(self, handle) -> dict:
        self._running.discard(handle)
        try:
            return self.ray.get(handle)
        except (self.ray.exceptions.WorkerCrashedError, self.ray.exceptions.NodeDiedError) as error:
            raise WorkerLost(f"its Ray worker died {self.MAX_RETRIES + 1} times") from error

    def recover(self) -> None:
        pass

    def close(self, cancel: bool = False) -> None:
        if cancel:
            for reference in self._running:
                self.ray.cancel(reference, force=True)
        self.ray.shutdown()


def engine_for(cluster: str | None, jobs: int | None, settings: BatchSettings, work):
    """The engine the command line asks for: --cluster dask://HOST:PORT or ray://HOST:PORT, else --jobs local
    workers (default: one per core)."""
    if cluster:
        if cluster.startswith("dask://"):
            return DaskEngine(cluster, settings, work)
        if cluster.startswith("ray://"):
            return RayEngine(cluster, settings, work)
        raise InputError(f"--cluster {cluster}: use dask://HOST:PORT or ray://HOST:PORT")
    return LocalEngine(jobs, settings, work)
