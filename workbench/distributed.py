"""Where blocks of work run: in this process, in local worker processes, or on a Dask cluster.

:func:`map_blocks` is the one door. ``fn(block)`` is applied to every block and the results
come back in block order, whoever computed them, so a result never depends on the worker
count or the scheduler. Work that every block shares (a sweep's job) is handed over once
per process through ``initializer(*initargs)``, as :mod:`workbench.pool` does.

- ``scheduler=None``: one worker runs the blocks here, in order; several run them in a
  :func:`workbench.pool.worker_pool` (processes that stop together on Ctrl-C or a failure).
- ``scheduler="tcp://HOST:PORT"``: the blocks are tasks of an existing Dask cluster
  (``dask.distributed``). The shared arguments travel once, as a task of their own (a worker
  that lost them recomputes them from the scheduler's copy, which scattered data could not);
  each block is a task with a key of its own in this run. A task whose worker dies is
  rescheduled by Dask on another worker and a task that raises an unexpected exception is
  retried (``retries=3``); a :class:`~workbench.errors.WorkbenchError` (bad input) is not
  retried, it comes back as the error it is. The workbench only connects a client and closes
  it: it never starts or stops a cluster.

Warnings a block raises in another process are shown here, in block order, as they would be
in one process. A scheduler that cannot be reached is an :class:`~workbench.errors.InputError`
on ``--scheduler`` (exit 2), raised before any block runs (:func:`check_scheduler` lets a
command find out before it starts its progress bar).

Dask is the optional ``dask`` extra (``pip install 'fq-workbench[dask]'``): it is imported only
when a ``--scheduler`` is given, and a missing ``distributed`` package is the same one-line
error on ``--scheduler`` naming the extra (:data:`INSTALL_DASK`).
"""

from __future__ import annotations

import logging
import threading
import uuid
import warnings
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import CancelledError
from contextlib import contextmanager, suppress
from typing import Any

from workbench import __version__
from workbench.errors import InputError, WorkbenchError
from workbench.pool import worker_pool

__all__ = ["map_blocks", "check_scheduler", "CONNECT_TIMEOUT", "RETRIES", "INSTALL_DASK"]

#: seconds to wait for the scheduler to answer (a closed port is retried until then)
CONNECT_TIMEOUT = 20.0
#: re-runs of a task that raised an unexpected exception (a worker's death is rescheduled by
#: Dask itself, up to its ``distributed.scheduler.allowed-failures``)
RETRIES = 3
#: what a missing Dask says to install
INSTALL_DASK = "pip install 'fq-workbench[dask]'"

Warned = tuple[type[Warning], str, str, int]  # category, message, filename, line


def map_blocks(
    fn: Callable[[Any], Any],
    blocks: Sequence[Any],
    *,
    workers: int = 1,
    scheduler: str | None = None,
    initializer: Callable[..., None] | None = None,
    initargs: tuple[Any, ...] = (),
    progress: Callable[[Any], Any] | None = None,
) -> list[Any]:
    """``[fn(b) for b in blocks]``, computed here, by ``workers`` processes or on the Dask
    cluster at ``scheduler``. ``initializer(*initargs)`` runs in every process that computes
    blocks (this one too, when it does) before its first block; ``progress(block)`` is called
    here with each block as it finishes (in the order they finish)."""
    blocks = list(blocks)
    if scheduler is not None:
        return _on_dask(fn, blocks, scheduler, initializer, initargs, progress)
    if min(workers, len(blocks)) <= 1:
        if initializer is not None:
            initializer(*initargs)
        out = []
        for b in blocks:
            out.append(fn(b))
            if progress:
                progress(b)
        return out
    results = _InOrder(len(blocks))
    tasks = [(fn, i, b) for i, b in enumerate(blocks)]
    with worker_pool(min(workers, len(blocks)), initializer=initializer, initargs=initargs) as pool:
        for i, result, warned in pool.imap_unordered(_local_block, tasks):
            results.put(i, result, warned)
            if progress:
                progress(blocks[i])
    return results.done()


def check_scheduler(address: str) -> None:
    """Connect to the scheduler at ``address`` and disconnect: a command checks it before its
    progress bar starts, so that an unreachable scheduler fails as any bad input does (one
    line, exit 2, nothing written) before the work begins."""
    _require_distributed()  # its loggers, made on import, are the ones to quiet

    with _quiet("distributed"):
        _connect(address).close()


# ----------------------------------------------------------------------------- in the workers


def _captured(fn: Callable[[Any], Any], block: Any) -> tuple[Any, list[Warned]]:
    """``fn(block)`` and the warnings it raised (to be shown by the process that asked)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")  # the asking process's filters decide what is shown
        result = fn(block)
    return result, [(w.category, str(w.message), w.filename, w.lineno) for w in caught]


def _local_block(task: tuple[Callable[[Any], Any], int, Any]) -> tuple[int, Any, list[Warned]]:
    fn, i, block = task
    result, warned = _captured(fn, block)
    return i, result, warned


class _Opaque:
    """A value Dask passes through untouched (it looks inside tuples, lists and dicts for
    tasks and futures; a block or the shared arguments hold neither)."""

    __slots__ = ("value",)

    def __init__(self, value: Any) -> None:
        self.value = value


class _Failed:
    """A block's :class:`WorkbenchError`, returned rather than raised: bad input fails the
    same way every time, so Dask must not retry it."""

    __slots__ = ("error",)

    def __init__(self, error: WorkbenchError) -> None:
        self.error = error


#: one workbench block at a time per worker process: the initializer sets process globals
#: (``sweep.run._JOB``), which another run's block on a second thread must not replace mid-block
_LOCK = threading.Lock()
_READY: list[str] = [""]  # the run whose initializer last ran in this process


def _held(value: _Opaque) -> _Opaque:
    return value


def _dask_block(
    block: _Opaque,
    *,
    fn: Callable[[Any], Any],
    initializer: Callable[..., None] | None,
    shared: _Opaque,
    run: str,
    version: str,
) -> tuple[Any, list[Warned]] | _Failed:
    if version != __version__:
        why = f"a Dask worker runs workbench {__version__}, this command {version}: install the same version there"
        return _Failed(WorkbenchError(why))
    with _LOCK:
        try:
            if initializer is not None and _READY[0] != run:
                initializer(*shared.value)
                _READY[0] = run
            return _captured(fn, block.value)
        except WorkbenchError as exc:
            return _Failed(exc)


# ------------------------------------------------------------------------------- in the caller


class _InOrder:
    """Results put in any order; each block's warnings shown as soon as every earlier block's
    have been (block order, as one process would show them)."""

    def __init__(self, n: int) -> None:
        self.results: list[Any] = [None] * n
        self.warned: dict[int, list[Warned]] = {}
        self.shown = 0
        self.registry: dict[Any, Any] = {}  # one warning text once per run, as in one process

    def put(self, i: int, result: Any, warned: list[Warned]) -> None:
        self.results[i] = result
        self.warned[i] = warned
        while self.shown in self.warned:
            for category, message, filename, lineno in self.warned.pop(self.shown):
                warnings.warn_explicit(message, category, filename, lineno, registry=self.registry)
            self.shown += 1

    def done(self) -> list[Any]:
        return self.results


def _require_distributed() -> None:
    """Import ``distributed`` (the ``dask`` extra), or say in one line how to install it."""
    try:
        import distributed  # noqa: F401
    except ImportError as exc:
        raise InputError(
            f"a Dask scheduler needs the dask extra, which is not installed ({exc.name or exc}): {INSTALL_DASK}",
            key="--scheduler",
        ) from None


def _connect(address: str) -> Any:
    if not address.strip():
        raise InputError("empty scheduler address (expected tcp://HOST:PORT)", key="--scheduler")
    _require_distributed()
    from distributed import Client
    from distributed.comm.addressing import parse_address
    from distributed.comm.registry import get_backend

    try:  # a malformed address fails here: a Client whose start-up fails on it hangs the exit (its __del__)
        scheme, where = parse_address(address)
        _host, port = get_backend(scheme).get_address_host_port(where)
        if not 0 < port < 65536:
            raise ValueError(f"port {port} out of range")
    except (ValueError, TypeError, NotImplementedError) as exc:
        raise InputError(f"cannot reach the Dask scheduler at {address}: {str(exc) or 'not a network address'}",
                         key="--scheduler") from None
    try:
        return Client(address, timeout=CONNECT_TIMEOUT, set_as_default=False)
    except Exception as exc:  # noqa: BLE001 - whatever stops the connection (refused, a timeout, a name unknown)
        raise InputError(f"cannot reach the Dask scheduler at {address}: {_text(exc)}", key="--scheduler") from None


def _on_dask(
    fn: Callable[[Any], Any],
    blocks: list[Any],
    address: str,
    initializer: Callable[..., None] | None,
    initargs: tuple[Any, ...],
    progress: Callable[[Any], Any] | None,
) -> list[Any]:
    _require_distributed()  # its loggers, made on import, are the ones to quiet

    with _quiet("distributed"):
        client = _connect(address)
        return _run(client, fn, blocks, address, initializer, initargs, progress)


@contextmanager
def _quiet(name: str) -> Iterator[None]:
    """The client's own log off while it runs: it logs a lost connection as a traceback, and
    the command says what went wrong in one line."""
    # distributed gives some of its loggers (distributed.client) levels and handlers of their own
    loggers = [logging.getLogger(n) for n in list(logging.root.manager.loggerDict)
               if n == name or n.startswith(f"{name}.")]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)


def _text(exc: BaseException) -> str:
    """An exception's message on one line (Dask's span several)."""
    return " ".join(str(exc).split())


def _run(
    client: Any,
    fn: Callable[[Any], Any],
    blocks: list[Any],
    address: str,
    initializer: Callable[..., None] | None,
    initargs: tuple[Any, ...],
    progress: Callable[[Any], Any] | None,
) -> list[Any]:
    from distributed import KilledWorker, as_completed

    run = uuid.uuid4().hex  # keys of this run only: nothing is taken from another run's results
    name = getattr(fn, "__name__", type(fn).__name__)
    futures: list[Any] = []
    shared: Any = None
    finished = False
    try:
        shared = client.submit(_held, _Opaque(initargs), key=f"workbench-shared-{run}", pure=False)
        keys = [f"workbench-{name}-{run}-{i}" for i in range(len(blocks))]
        futures = client.map(
            _dask_block, [_Opaque(b) for b in blocks], key=keys, retries=RETRIES, pure=False,
            fn=fn, initializer=initializer, shared=shared, run=run, version=__version__,
        )
        where = {f.key: i for i, f in enumerate(futures)}
        results = _InOrder(len(blocks))
        for fut in as_completed(futures, loop=client.loop):  # this client (it is not the default one)
            i = where[fut.key]
            try:
                out = fut.result()
            except KilledWorker as exc:
                why = f"Dask workers died running block {i + 1} of {len(blocks)} each time: {_text(exc)}"
                raise WorkbenchError(why) from None
            except (CancelledError, OSError) as exc:  # OSError: the connection itself (CommClosedError)
                raise WorkbenchError(f"lost the Dask scheduler at {address}: {_text(exc)}") from None
            except ImportError as exc:
                raise WorkbenchError(
                    f"a Dask worker cannot import what the blocks need ({_text(exc)}): install workbench "
                    f"{__version__} there"
                ) from None
            if isinstance(out, _Failed):
                raise out.error
            results.put(i, *out)
            if progress:
                progress(blocks[i])
        finished = True
        return results.done()
    finally:
        if not finished:  # a failed or interrupted run leaves nothing queued on the cluster
            with suppress(Exception):  # best effort: the scheduler may be the thing that failed
                client.cancel([f for f in (*futures, shared) if f is not None])
        client.close()
