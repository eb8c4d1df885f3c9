"""Worker processes that stop with their parent.

``report`` (several aircraft) and ``sweep --workers N`` run their jobs in a process pool. On
Ctrl-C, or when one job fails, the parent terminates every worker at once (SIGTERM) instead
of letting the queued jobs run on: a worker turns SIGTERM into ``SystemExit`` so the job's
``finally`` clauses remove its staged, incomplete files, and it ignores SIGINT (the terminal
sends Ctrl-C to the whole process group; the parent alone decides). :func:`signals_held`
defers both signals over the few renames that put a job's files in place, so an interrupt
leaves all of them or none.
"""

from __future__ import annotations

import multiprocessing
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from multiprocessing.pool import Pool
from typing import Any

__all__ = ["worker_pool", "signals_held"]

_HELD = (signal.SIGINT, signal.SIGTERM)


def _terminated(signum: int, _frame: Any) -> None:
    raise SystemExit(128 + signum)  # unwinds the job: its staged files are removed on the way out


def _worker_start(initializer: Callable[..., None] | None, initargs: tuple[Any, ...]) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _terminated)
    if initializer is not None:
        initializer(*initargs)


@contextmanager
def worker_pool(
    workers: int, initializer: Callable[..., None] | None = None, initargs: tuple[Any, ...] = ()
) -> Iterator[Pool]:
    """A ``multiprocessing`` pool whose workers are terminated when the block is left by an
    exception (KeyboardInterrupt included) and joined when it ends normally."""
    ctx = multiprocessing.get_context("spawn" if sys.platform == "darwin" else "fork")
    pool = ctx.Pool(workers, initializer=_worker_start, initargs=(initializer, initargs))
    try:
        yield pool
    except BaseException:
        _stop(pool)
        raise
    pool.close()
    pool.join()


#: seconds to wait for ``Pool.terminate`` before the workers are killed (SIGKILL), then again
#: before the parent gives up on the pool and leaves (its handler threads are daemons)
STOP_WAIT = (20.0, 10.0)


def _stop(pool: Pool) -> None:
    """``pool.terminate()`` (SIGTERM to every worker, then joined: none keeps rendering),
    bounded in time. It can block for good: it first takes the task queue's read lock, which a
    worker blocked on the empty queue holds, or a worker can sit in C code that never returns
    to the interpreter to see SIGTERM; an interrupted command must still end."""
    workers = list(getattr(pool, "_pool", ()))  # the worker processes (a private attribute of Pool)
    stopper = threading.Thread(target=pool.terminate, daemon=True)
    stopper.start()
    stopper.join(STOP_WAIT[0])
    if stopper.is_alive():
        for w in workers:
            if w.exitcode is None:
                w.kill()
        stopper.join(STOP_WAIT[1])


@contextmanager
def signals_held() -> Iterator[None]:
    """Defer SIGINT and SIGTERM over a short critical section (main thread only), then deliver
    the first one that arrived to the handler that was in place."""
    got: list[int] = []

    def hold(signum: int, _frame: Any) -> None:
        got.append(signum)

    previous = {s: signal.signal(s, hold) for s in _HELD}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if got:
            signal.raise_signal(got[0])
