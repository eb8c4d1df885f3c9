"""Atomic output files: a reader never sees a half-written file, and a failure leaves none.

Every output of the commands (results and audit JSON, JUnit XML, reports, imported aircraft
files, sweep tables) goes through :func:`write_atomic` or, when several files must appear
together or not at all, :func:`write_all`. Each file is written to a temporary file beside
it and renamed over it. A path that exists but is not a regular file (``/dev/stdout``, a
fifo) is written in place: renaming over it would replace the device.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

from workbench.errors import WorkbenchError

__all__ = ["write_atomic", "write_all", "make_folder", "cannot_write", "check_output"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _bytes(content: str | bytes) -> bytes:
    return content.encode("utf-8") if isinstance(content, str) else content


def _is_device(p: Path) -> bool:
    return p.exists() and not p.is_file()


def cannot_write(p: Path, exc: OSError, what: str = "cannot write") -> WorkbenchError:
    """One line naming the path and why: a file where a folder of the path should be, a full
    disk, a missing permission."""
    for folder in p.parents:  # the first existing folder of the path decides
        if folder.exists():
            if not folder.is_dir():
                return WorkbenchError(f"{p}: {what} ({folder} is a file, not a folder)")
            break
    if p.is_dir():
        return WorkbenchError(f"{p}: {what} (a folder is there)")
    return WorkbenchError(f"{p}: {what} ({exc.strerror or exc})")


def make_folder(path: str | Path) -> Path:
    """``path`` as an existing folder (made when missing), or a one-line error."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        if p.exists() and not p.is_dir():
            raise WorkbenchError(f"{p}: cannot make the output folder (a file is there)") from None
        raise cannot_write(p, exc, "cannot make the output folder") from None
    return p


def _stage(p: Path, content: str | bytes) -> str:
    """Write ``content`` to a temporary file beside ``p``; returns its name."""
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=".tmp")
    except OSError as exc:
        raise cannot_write(p, exc) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(_bytes(content))
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; CI artifacts and web folders need the usual mode
    except OSError as exc:  # a full disk, a quota
        Path(tmp).unlink(missing_ok=True)
        raise cannot_write(p, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return tmp


def write_atomic(path: str | Path, content: str | bytes) -> None:
    """Write one file atomically (text as UTF-8)."""
    write_all([(path, content)])


def write_all(outputs: Sequence[tuple[str | Path, str | bytes]]) -> None:
    """Every output staged beside its path, then all renamed: a failure leaves none."""
    for path, _c in outputs:
        if str(path) == "-":  # not a file named '-' beside the user's other files
            raise WorkbenchError("'-' is not an output file name here: give a file name (stdout carries the summary)")
    staged: list[tuple[str, Path]] = []
    direct = [(Path(path), c) for path, c in outputs if _is_device(Path(path))]
    try:
        for path, content in outputs:
            if not _is_device(Path(path)):
                staged.append((_stage(Path(path), content), Path(path)))
    except BaseException:
        for tmp, _p in staged:
            Path(tmp).unlink(missing_ok=True)
        raise
    for i, (tmp, p) in enumerate(staged):
        try:
            os.replace(tmp, p)
        except OSError as exc:  # e.g. a folder of that name: the others are not renamed either
            for later, _p in staged[i:]:
                Path(later).unlink(missing_ok=True)
            raise cannot_write(p, exc) from None
    for p, content in direct:  # written in place, last
        try:
            with p.open("wb") as f:
                f.write(_bytes(content))
        except OSError as exc:  # /dev/full, a fifo with no reader that closed
            raise cannot_write(p, exc) from None


def check_output(path: str | None, option: str, folder: bool = False) -> None:
    """Refuse an output that cannot be written, before anything is computed."""
    if path is None:
        return
    p = Path(path)
    if folder and p.exists() and not p.is_dir():
        raise WorkbenchError(f"{option} {path!r}: exists and is not a folder")
    if not folder and p.is_dir():
        raise WorkbenchError(f"{option} {path!r}: is a folder, expected a file name")
    base = p if folder else p.parent
    while not base.exists() and base != base.parent:
        base = base.parent
    if not base.is_dir() or not os.access(base, os.W_OK | os.X_OK):
        raise WorkbenchError(f"{option} {path!r}: cannot write in {str(base)!r}")
