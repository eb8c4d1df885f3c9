"""The workbench's Python API: what the command line does, as functions a notebook or a
script calls. The commands (``workbench check``, ``sweep``, ``uncertainty``, ``report``,
``audit``) are thin shells over these functions, so a document made here is the document
the command writes, byte for byte once serialised (``to_json()``).

Only the names in ``__all__`` (re-exported as ``workbench.<name>``) are the stable API;
every other module and name of the package is internal and may change between versions.

>>> import workbench
>>> results = workbench.check(workbench.load_aircraft("navion"))
>>> results.findings_frame()        # one row per finding, with the unit of its numbers
>>> results                         # in Jupyter: the compliance matrix

Bad input (a missing file, an unknown key, an unknown condition, a bad grid) raises
:class:`workbench.errors.InputError` with a one-line message naming the file, condition and
key; the command line prints that line and exits with code 2. Other failures the user can
act on (an output that cannot be written, an unreachable scheduler, a missing PDF engine)
are its base class :class:`workbench.errors.WorkbenchError`, with the same one-line message.
"""

from __future__ import annotations

import copy
import json
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

from workbench.errors import InputError, WorkbenchError

if TYPE_CHECKING:  # the numerical libraries are imported when a function runs
    import pandas as pd

    from workbench.aircraft.loader import Aircraft
    from workbench.audit.regression import Baseline
    from workbench.catalogue.records import Catalogue
    from workbench.report.compliance import ReportFiles
    from workbench.sweep.run import SweepJob, SweepResult
    from workbench.uncertainty.run import UncertaintyJob

__all__ = [
    "embedded_aircraft",
    "load_aircraft",
    "load_catalogue",
    "check",
    "write_results",
    "sweep",
    "uncertainty",
    "report",
    "audit",
    "Results",
    "ConditionResults",
    "Sweep",
    "Uncertainty",
    "Reports",
    "Audit",
    "InputError",
    "WorkbenchError",
]

#: an aircraft: a loaded one, an embedded id ("navion") or the path of an aircraft file
AircraftLike = Union["Aircraft", str, "os.PathLike[str]"]
#: a requirement catalogue: a loaded one, a folder of requirement files, or None (the shipped one)
CatalogueLike = Union["Catalogue", str, "os.PathLike[str]", None]
#: an audit or report baseline: a results JSON file, a history entry (last, a run id, a
#: date), or results in memory
BaselineLike = Union[str, "os.PathLike[str]", "Results", Sequence["Results"]]


# ---------------------------------------------------------------------------- inputs


def embedded_aircraft() -> list[str]:
    """The ids of the embedded aircraft (what ``workbench list`` lists), sorted."""
    from workbench.aircraft.database import embedded_ids

    return embedded_ids()


def load_aircraft(path_or_id: str | os.PathLike[str]) -> Aircraft:
    """The aircraft of an embedded id (``"navion"``, see ``workbench list``) or of an aircraft
    file (a path; ``.yaml``/``.yml``, or any existing file), validated and in internal units
    (ft, lbf, slug, s, rad). Raises :class:`InputError` naming the file and key when the file
    is unusable, or the argument when it is neither a file nor an embedded id."""
    from workbench.aircraft.database import resolve_aircraft

    return resolve_aircraft(os.fspath(path_or_id))


def load_catalogue(folder: str | os.PathLike[str] | None = None) -> Catalogue:
    """The requirement catalogue of ``folder`` (every ``*.yaml`` in it), or the shipped one.
    Validated hard: a bad record raises :class:`InputError` naming its file, record and key."""
    from workbench.catalogue.records import load_catalogue as load

    return load(Path(folder) if folder else None)


def _aircraft(given: AircraftLike) -> Aircraft:
    from workbench.aircraft.loader import Aircraft

    return given if isinstance(given, Aircraft) else load_aircraft(given)


def _catalogue(given: CatalogueLike) -> Catalogue:
    from workbench.catalogue.records import Catalogue

    return given if isinstance(given, Catalogue) else load_catalogue(given)


def _many(given: AircraftLike | Sequence[AircraftLike]) -> list[AircraftLike]:
    if isinstance(given, (str, os.PathLike)) or not isinstance(given, Sequence):
        return [given]
    return list(given)


# ---------------------------------------------------------------------------- check


class ConditionResults:
    """One condition of a :class:`Results`: its modes, metrics and findings. In Jupyter it
    shows as its modes table."""

    def __init__(self, document: dict[str, Any], aircraft: str, catalogue: Catalogue | None) -> None:
        self._doc = document
        self._aircraft = aircraft
        self._catalogue = catalogue

    @property
    def id(self) -> str:
        return str(self._doc["id"])

    def to_dict(self) -> dict[str, Any]:
        """This condition's entry of the results document (a copy)."""
        return copy.deepcopy(self._doc)

    def modes_frame(self) -> pd.DataFrame:
        """One row per mode; the unit of each column in its name (``wn [rad/s]``)."""
        from workbench.results.tables import modes_frame

        return modes_frame(self._doc)

    def findings_frame(self) -> pd.DataFrame:
        """The findings of this condition (as :meth:`Results.findings_frame`)."""
        from workbench.results.tables import findings_frame

        return findings_frame({"aircraft": self._aircraft, "conditions": [self._doc]}, self._catalogue)

    def metrics_frame(self) -> pd.DataFrame:
        """The metrics of this condition (as :meth:`Results.metrics_frame`)."""
        from workbench.results.tables import metrics_frame

        return metrics_frame({"aircraft": self._aircraft, "conditions": [self._doc]})

    def _repr_html_(self) -> str:
        from workbench.results.tables import modes_html

        return modes_html(self._doc, self._aircraft)

    def __repr__(self) -> str:
        return f"<ConditionResults {self._aircraft} {self.id}: {len(self._doc['modes'])} modes>"


class Results:
    """The results of :func:`check`: the results document of one aircraft (what ``workbench
    check --json`` writes), the aircraft and the catalogue it was graded against. In Jupyter
    it shows as its compliance matrix."""

    def __init__(self, document: dict[str, Any], aircraft: Aircraft | None, catalogue: Catalogue | None) -> None:
        self._doc = document
        self.aircraft = aircraft
        self.catalogue = catalogue

    @property
    def aircraft_id(self) -> str:
        return str(self._doc["aircraft"])

    @property
    def document(self) -> dict[str, Any]:
        """The results document itself, as :class:`Sweep` and the others hold theirs (read it;
        :meth:`to_dict` gives a copy to change)."""
        return self._doc

    @property
    def conditions(self) -> list[ConditionResults]:
        """The conditions, in the file's order."""
        return [ConditionResults(c, self.aircraft_id, self.catalogue) for c in self._doc["conditions"]]

    def condition(self, condition_id: str) -> ConditionResults:
        """The condition ``condition_id``; :class:`InputError` when there is none."""
        for c in self.conditions:
            if c.id == condition_id:
                return c
        ids = ", ".join(c.id for c in self.conditions)
        raise InputError(f"no condition {condition_id!r} (the conditions: {ids})", file=self.aircraft_id)

    def counts(self) -> dict[str, int]:
        """How many findings have each status (pass, fail, not-evaluated, not-applicable)."""
        out: dict[str, int] = {}
        for c in self._doc["conditions"]:
            for f in c["findings"]:
                out[f["status"]] = out.get(f["status"], 0) + 1
        return out

    def to_dict(self) -> dict[str, Any]:
        """The results document (a copy; infinite numbers as floats, written "inf" by
        :meth:`to_json`)."""
        return copy.deepcopy(self._doc)

    def to_json(self) -> str:
        """The results document as ``workbench check --json`` writes it, byte for byte."""
        from workbench.results.document import dumps

        return dumps(self._doc)

    def write_json(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`to_json` to ``path`` atomically; returns the path."""
        from workbench.files import write_atomic

        write_atomic(os.fspath(path), self.to_json())
        return Path(path)

    def findings_frame(self) -> pd.DataFrame:
        """One row per finding of every condition: aircraft, condition, requirement, where it is
        printed (document, paragraph, table, figure, page), metric, ``value`` and
        ``margin_in_unit`` in ``unit``, status, Level, required Level, the normalised
        ``margin``, verified and the reason of a finding not evaluated."""
        from workbench.results.tables import findings_frame

        return findings_frame(self._doc, self.catalogue)

    def metrics_frame(self) -> pd.DataFrame:
        """One row per metric of every condition: ``value`` in ``unit``, or the reason why the
        metric has no value."""
        from workbench.results.tables import metrics_frame

        return metrics_frame(self._doc)

    def _repr_html_(self) -> str:
        from workbench.results.tables import compliance_html

        return compliance_html(self._doc, self.catalogue)

    def __repr__(self) -> str:
        counts = ", ".join(f"{n} {s}" for s, n in sorted(self.counts().items()))
        return f"<Results {self.aircraft_id}: {len(self._doc['conditions'])} conditions; {counts or 'no findings'}>"


def check(aircraft: AircraftLike, catalogue: CatalogueLike = None) -> Results:
    """Evaluate every condition of ``aircraft`` against ``catalogue`` (the shipped one by
    default): what ``workbench check`` does. ``check(a).to_json()`` is the text ``workbench
    check a --json`` writes."""
    from workbench.results.document import results_document

    ac = _aircraft(aircraft)
    cat = _catalogue(catalogue)
    return Results(results_document(ac, catalogue=cat), ac, cat)


def write_results(results: Results | Sequence[Results], path: str | os.PathLike[str]) -> str:
    """Write one results document (as ``workbench check --json``) or a JSON list of several
    (a baseline for :func:`audit` and ``workbench audit --baseline``), atomically; returns
    the path."""
    from workbench.files import write_atomic
    from workbench.results.document import dumps

    if isinstance(results, Results):
        text = results.to_json()
    else:
        docs = [r.document for r in results]
        if not docs:
            raise InputError("write_results: no results to write", file=os.fspath(path))
        text = dumps(docs)  # a JSON list of documents: what `audit --baseline` reads
    write_atomic(os.fspath(path), text)
    return os.fspath(path)


# ---------------------------------------------------------------------------- sweep


def _check_scheduler(scheduler: str | None, workers: int | None) -> None:
    if scheduler is None:
        return
    if workers is not None and workers != 1:
        raise InputError("workers counts local processes; with a scheduler the cluster's workers run the work")
    from workbench.distributed import check_scheduler

    check_scheduler(scheduler)


def _cg_ref(text: str | None, varies: Sequence[Any]) -> float | None:
    from workbench.sweep.grid import SweepError
    from workbench.units import UnitParseError, to_internal

    if not any(v.name == "cg" for v in varies):
        if text is not None:
            raise SweepError("--cg-ref: only used with --vary cg=...")
        return None
    if text is None:
        raise SweepError("--vary cg: needs --cg-ref, the centre of gravity of the condition's data (fraction of cbar)")
    try:
        return to_internal(text, "dimensionless")
    except UnitParseError as exc:
        raise SweepError(f"--cg-ref {text!r}: {exc}") from None


def _written(outputs: list[tuple[str, str | bytes]]) -> list[str]:
    from workbench.files import write_all

    write_all(outputs)  # everything is rendered before anything is written
    return [p for p, _c in outputs]


@dataclass(frozen=True, repr=False)
class _GridRun:
    """What :class:`Sweep` and :class:`Uncertainty` share: a document computed over a stack of
    points (grid points or samples), its table of points and its report, written together."""

    document: dict[str, Any]
    job: Any
    result: SweepResult
    catalogue: Catalogue
    elapsed: float

    def to_dict(self) -> dict[str, Any]:
        return copy.deepcopy(self.document)

    def to_json(self) -> str:
        """The document as the command's ``--json`` writes it."""
        from workbench.results.document import dumps

        return dumps(self.document)

    def table(self) -> pd.DataFrame:
        raise NotImplementedError

    def report_html(self) -> str:
        raise NotImplementedError

    def report_name(self) -> str:
        raise NotImplementedError

    def _table_bytes(self, frame: pd.DataFrame) -> bytes:
        raise NotImplementedError

    def write(
        self,
        json: str | os.PathLike[str] | None = None,
        table: str | os.PathLike[str] | None = None,
        report: str | os.PathLike[str] | None = None,
    ) -> list[str]:
        """Write the document (``json``), the Parquet table (``table``) and the report into the
        folder ``report``, as the command's ``--json --table --report`` do: all of them or
        none. Returns the paths written."""
        outputs: list[tuple[str, str | bytes]] = []
        if json:
            outputs.append((os.fspath(json), self.to_json()))
        if table:
            outputs.append((os.fspath(table), self._table_bytes(self.table())))
        if report:
            outputs.append((os.path.join(os.fspath(report), self.report_name()), self.report_html()))
        return _written(outputs)


@dataclass(frozen=True, repr=False)
class Sweep(_GridRun):
    """The result of :func:`sweep`: the sweep document (``to_dict``), the table of points
    (``table``), the envelope report (``report_html``); ``elapsed`` is the seconds the grid's
    evaluation took."""

    job: SweepJob

    def table(self) -> pd.DataFrame:
        """One row per grid point: the flight condition, the swept metrics and each
        requirement's status and Level; units in the column names (``speed [ft/s]``)."""
        from workbench.sweep.document import sweep_table

        return sweep_table(self.job, self.result)

    def report_html(self) -> str:
        """The envelope report (one self-contained HTML page)."""
        from workbench.report.sweep import render_sweep_report

        return render_sweep_report(self.document, self.result, self.job)

    def report_name(self) -> str:
        return f"{self.job.aircraft.id}-{self.job.condition.id}-sweep.html"

    def __repr__(self) -> str:
        d = self.document
        what = f"{d['points']} points, {len(d['requirements'])} requirements"
        return f"<Sweep {d['aircraft']} {d['condition']['id']}: {what}>"

    def _table_bytes(self, frame: pd.DataFrame) -> bytes:
        from workbench.sweep.document import table_bytes

        return table_bytes(frame)


def sweep(
    aircraft: AircraftLike,
    condition: str,
    vary: str | Sequence[str],
    *,
    cg_ref: str | None = None,
    bare: bool = False,
    catalogue: CatalogueLike = None,
    workers: int = 1,
    scheduler: str | None = None,
    progress: Callable[[int, int], Any] | None = None,
) -> Sweep:
    """The requirements of ``aircraft``'s ``condition`` over a grid (``workbench sweep``).

    ``vary``: one or more ``NAME=START:STOP:N`` (NAME in speed, altitude, weight, cg; e.g.
    ``"speed=200ft/s:400ft/s:100"``); ``cg_ref``: the centre of gravity of the condition's data
    (fraction of cbar, with a cg grid); ``bare``: sweep the bare airframe of an augmented
    condition; ``workers`` local processes or the Dask ``scheduler`` at ``tcp://HOST:PORT``
    (the same bytes either way); ``progress(points, total)`` is called with 0 when the
    evaluation starts, then with each block of points done."""
    from workbench.sweep.document import sweep_document
    from workbench.sweep.grid import make_grid, parse_vary, sweep_condition
    from workbench.sweep.run import SweepJob, run_sweep, swept_records

    varies = [vary] if isinstance(vary, str) else list(vary)
    grid = make_grid([parse_vary(v) for v in varies])
    ref = _cg_ref(cg_ref, grid.varies)
    _check_scheduler(scheduler, workers)
    ac = _aircraft(aircraft)
    fc = sweep_condition(ac, condition, bare, grid, ref)
    cat = _catalogue(catalogue)
    records, skipped = swept_records(cat, ac.basis)
    job = SweepJob(ac, fc, grid, ref, tuple(records))
    if progress:
        progress(0, grid.size)
    start = time.perf_counter()
    tick = (lambda n: progress(n, grid.size)) if progress else None
    res = run_sweep(job, workers, progress=tick, scheduler=scheduler)
    elapsed = time.perf_counter() - start
    return Sweep(sweep_document(job, res, cat, skipped), job, res, cat, elapsed)


# ---------------------------------------------------------------------------- uncertainty


@dataclass(frozen=True, repr=False)
class Uncertainty(_GridRun):
    """The result of :func:`uncertainty`: the uncertainty document (``to_dict``: P(Level) per
    requirement, the drivers, the pinned runs), the table of samples (``table``) and the
    report (``report_html``); ``elapsed``: the seconds the samples took."""

    job: UncertaintyJob

    def table(self) -> pd.DataFrame:
        """One row per sample: its inputs, the swept metrics and each requirement's status,
        Level and margin; units in the column names (``aero.Cn_r [1/rad]``)."""
        from workbench.uncertainty.document import uncertainty_table

        return uncertainty_table(self.job, self.result)

    def report_html(self) -> str:
        from workbench.report.uncertainty import render_uncertainty_report

        return render_uncertainty_report(self.document, self.result, self.job, self.catalogue)

    def report_name(self) -> str:
        return f"{self.job.aircraft.id}-{self.job.condition.id}-uncertainty.html"

    def __repr__(self) -> str:
        d = self.document
        return f"<Uncertainty {d['aircraft']} {d['condition']}: {d['samples']} samples, seed {d['seed']}>"

    def _table_bytes(self, frame: pd.DataFrame) -> bytes:
        from workbench.uncertainty.document import table_bytes

        return table_bytes(frame)


def _pin_drivers(doc: dict[str, Any], job: UncertaintyJob, workers: int, scheduler: str | None) -> None:
    """For each failing or uncertain requirement, the run again with its two strongest drivers
    pinned at their nominal values (one run per distinct pair, the same samples of the other
    inputs): the document's ``pinned`` entry, "pin these down and P(Level 1) becomes ..."."""
    from workbench.report.uncertainty import uncertain
    from workbench.uncertainty.document import pinned_entry, pinned_names
    from workbench.uncertainty.run import pinned, run_uncertainty

    runs: dict[tuple[str, ...], Any] = {}
    grading = {rec.id: g for rec, _d, g in job.records}
    for f in doc["findings"]:
        names = pinned_names(f)
        if not uncertain(f) or not names or len(names) == len(job.spec.inputs):
            continue  # pinning every input is the nominal point: nothing to learn
        if names not in runs:
            runs[names] = run_uncertainty(pinned(job, names), workers, scheduler)
        f["pinned"] = pinned_entry(runs[names].findings[f["requirement"]], grading[f["requirement"]], names)


def uncertainty(
    aircraft: AircraftLike,
    condition: str,
    vary: str | Sequence[str] = (),
    *,
    samples: int = 10_000,
    seed: int = 0,
    catalogue: CatalogueLike = None,
    workers: int = 1,
    scheduler: str | None = None,
    progress: Callable[[int, int], Any] | None = None,
) -> Uncertainty:
    """Monte Carlo of ``aircraft``'s ``condition`` over its uncertain inputs (the file's
    ``uncertainty`` block and ``vary``, e.g. ``"aero.Cn_r=uniform(-20%,+20%)"``): what
    ``workbench uncertainty`` does. ``samples`` and ``seed`` fix the run (the same numbers give
    the same document); ``progress(samples, total)`` as in :func:`sweep`."""
    from workbench.sweep.grid import sweep_condition
    from workbench.sweep.run import swept_records
    from workbench.uncertainty.document import uncertainty_document
    from workbench.uncertainty.inputs import uncertainty_of
    from workbench.uncertainty.run import UncertaintyJob, evaluate_nominal, run_uncertainty
    from workbench.uncertainty.sensitivity import local_elasticities

    ac = _aircraft(aircraft)
    own = ac.condition(condition)  # the file's condition (its uncertainty block), named or refused
    fc = sweep_condition(ac, condition)
    spec = uncertainty_of(ac, own, [vary] if isinstance(vary, str) else list(vary))
    cat = _catalogue(catalogue)
    records, skipped = swept_records(cat, ac.basis)
    job = UncertaintyJob(ac, fc, spec, seed, samples, tuple(records))
    _check_scheduler(scheduler, workers)
    if progress:
        progress(0, samples)
    start = time.perf_counter()
    tick = (lambda n: progress(n, samples)) if progress else None
    res = run_uncertainty(job, workers, scheduler, progress=tick)
    elapsed = time.perf_counter() - start
    nominal, elasticities = evaluate_nominal(job), local_elasticities(job)
    doc = uncertainty_document(job, res, nominal, elasticities, cat, skipped)
    _pin_drivers(doc, job, workers, scheduler)
    return Uncertainty(doc, job, res, cat, elapsed)


# ---------------------------------------------------------------------------- baselines


def _read_baseline(given: BaselineLike, aircraft: Sequence[str], history: str | os.PathLike[str] | None) -> Baseline:
    """The baseline ``given``: results in memory, a results JSON file (``workbench check
    --json``, or a JSON list of them), or an entry of the results history at ``history``."""
    from workbench.audit import history as hist
    from workbench.audit import regression as audit
    from workbench.results.document import dumps

    if isinstance(given, Results) or (isinstance(given, Sequence) and not isinstance(given, str)):
        docs = [given] if isinstance(given, Results) else list(given)
        if not docs or not all(isinstance(d, Results) for d in docs):
            raise InputError("baseline: give a results file, a history entry, or one or more Results")
        out: dict[str, dict[str, Any]] = {}
        for r in docs:
            doc = json.loads(dumps(r.document))  # as a file written by `check --json` reads back
            audit.validate_results(doc, f"baseline {r.aircraft_id}")
            if doc["aircraft"] in out:
                raise InputError(f"aircraft {doc['aircraft']!r} appears twice", file="baseline")
            out[doc["aircraft"]] = doc
        what = "results in memory"
        return audit.Baseline(given=what, description=f"{what} ({', '.join(out)})", documents=out)
    text = os.fspath(given)
    if Path(text).is_file() or not hist.is_history_key(text):
        return audit.load_baseline_file(text)
    path = Path(history) if history else hist.default_path()
    picked, how = hist.select(path, text, aircraft)
    return audit.baseline_from_documents(text, how, picked, str(path))


# ---------------------------------------------------------------------------- audit


@dataclass(frozen=True, repr=False)
class Audit:
    """The result of :func:`audit`: the audit document (``to_dict``), today's results of
    each aircraft (``results``), the JUnit XML, the HTML report, the console summary and the
    command's exit code (0: nothing got worse; 1: a finding regressed, became not evaluated,
    lost margin beyond the tolerance, or was removed)."""

    document: dict[str, Any]
    results: list[Results]

    def __repr__(self) -> str:
        s = self.document["summary"]
        return f"<Audit of {len(self.results)} aircraft: {s['findings']} findings, {s['regressions']} regressions>"

    @property
    def exit_code(self) -> int:
        from workbench.audit.regression import exit_code

        return exit_code(self.document)

    def to_dict(self) -> dict[str, Any]:
        return copy.deepcopy(self.document)

    def to_json(self) -> str:
        """The audit document as ``workbench audit --json`` writes it."""
        from workbench.results.document import dumps

        return dumps(self.document)

    def junit_xml(self) -> str:
        from workbench.audit.regression import junit_xml

        return junit_xml(self.document)

    def html(self) -> str:
        from workbench.audit.regression import render_audit_html

        return render_audit_html(self.document)

    def summary(self) -> str:
        """What ``workbench audit`` prints."""
        from workbench.audit.regression import console_summary

        return console_summary(self.document)

    def _outputs(
        self, json: str | os.PathLike[str] | None, junit: str | os.PathLike[str] | None,
        html: str | os.PathLike[str] | None,
    ) -> list[tuple[str, str | bytes]]:
        wanted = ((json, self.to_json), (junit, self.junit_xml), (html, self.html))
        return [(os.fspath(path), make()) for path, make in wanted if path]

    def write(
        self,
        json: str | os.PathLike[str] | None = None,
        junit: str | os.PathLike[str] | None = None,
        html: str | os.PathLike[str] | None = None,
    ) -> list[str]:
        """Write the audit document, the JUnit XML and the HTML report: all of them or none."""
        return _written(self._outputs(json, junit, html))


_AUDIT_CATALOGUE: list[Any] = []  # the catalogue of this process's audit results (set once per worker)


def _audit_use(catalogue: Catalogue) -> None:
    _AUDIT_CATALOGUE[:] = [catalogue]


def _audit_results(ac: Aircraft) -> dict[str, Any]:
    from workbench.results.document import results_document

    return results_document(ac, catalogue=_AUDIT_CATALOGUE[0])


def audit(
    aircraft: AircraftLike | Sequence[AircraftLike],
    baseline: BaselineLike,
    *,
    tolerance: float | None = None,
    catalogue: CatalogueLike = None,
    workers: int = 1,
    scheduler: str | None = None,
    history: str | os.PathLike[str] | None = None,
) -> Audit:
    """Re-evaluate ``aircraft`` (one or several) and compare every finding with ``baseline``:
    what ``workbench audit`` does. ``baseline``: a results JSON file (``check --json``, or a
    JSON list of them), an entry of the results history at ``history`` (``last``, a run id,
    a date YYYY-MM-DD), or :class:`Results` in memory. ``tolerance``: the margin loss (a
    fraction, as the findings' margin) beyond which a same-Level finding is margin-reduced
    (default 0.05; ``float('inf')`` ignores margins)."""
    from workbench.audit import regression as audit_
    from workbench.distributed import map_blocks

    tol = audit_.DEFAULT_TOLERANCE if tolerance is None else tolerance
    planes = [_aircraft(a) for a in _many(aircraft)]  # every input is read before anything is written
    if not planes:
        raise InputError("give one or more aircraft")
    ids = [ac.id for ac in planes]
    if len(set(ids)) < len(ids):
        raise InputError(f"aircraft given twice: {', '.join(sorted({i for i in ids if ids.count(i) > 1}))}")
    base = _read_baseline(baseline, ids, history)
    cat = _catalogue(catalogue)
    if scheduler is not None and workers != 1:
        raise InputError("workers counts local processes; with a scheduler the cluster's workers run the work")
    docs = map_blocks(
        _audit_results, planes, workers=workers, scheduler=scheduler, initializer=_audit_use, initargs=(cat,)
    )
    doc = audit_.audit_document(base, docs, tol)
    return Audit(doc, [Results(d, ac, cat) for d, ac in zip(docs, planes, strict=True)])


# ---------------------------------------------------------------------------- report


@dataclass(frozen=True, repr=False)
class Reports:
    """The result of :func:`report`: each aircraft's report files (``files``: html, pdf and
    handout paths, None when not asked for) and results, the index page when one was written,
    and why a PDF that was asked for is missing (``pdf_errors``: the HTML is kept)."""

    folder: Path
    files: list[ReportFiles]
    results: list[Results]
    index: Path | None
    pdf_errors: list[str]

    def __repr__(self) -> str:
        return f"<Reports in {self.folder}: {', '.join(r.aircraft_id for r in self.results)}>"


#: the keys of ``report(control=...)``: the title page's document control
CONTROL_KEYS = ("number", "revision", "prepared", "checked", "approved")


def report(
    aircraft: AircraftLike | Sequence[AircraftLike],
    out: str | os.PathLike[str],
    *,
    formats: Sequence[str] = ("html",),
    handout: bool = False,
    catalogue: CatalogueLike = None,
    config: str | os.PathLike[str] | None = None,
    control: Mapping[str, str | None] | None = None,
    baseline: BaselineLike | None = None,
    index: bool | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    history: str | os.PathLike[str] | None = None,
    progress: Callable[[str | None, int], Any] | None = None,
) -> Reports:
    """The compliance reports of ``aircraft`` (one or several) in the folder ``out``: what
    ``workbench report`` does (each aircraft's files appear as a set: all of them or none).

    ``formats``: ``"html"`` and/or ``"pdf"`` (the command's default is both; here HTML only,
    as a PDF needs WeasyPrint); ``handout``: also the two-page design-review PDF;
    ``config``: a report configuration (YAML) and ``control`` its overrides (keys
    :data:`CONTROL_KEYS`: number, revision, prepared, checked, approved); ``baseline``: the
    revision history lists the findings that changed against it (as in :func:`audit`);
    ``index``: write ``index.html`` (default: when there are several aircraft); ``workers``:
    local processes (default one per aircraft, at most min(cores, 4)) or the Dask
    ``scheduler``; ``progress(aircraft_id, total)`` is called with None when the reports
    start, then with each aircraft's id as its files are written."""
    from workbench.distributed import map_blocks
    from workbench.files import make_folder
    from workbench.report.compliance import write_index
    from workbench.report.control import load_control

    given = dict(control or {})
    unknown = sorted(set(given) - set(CONTROL_KEYS))
    if unknown:
        raise InputError(f"control: unknown key {unknown[0]!r} (the keys: {', '.join(CONTROL_KEYS)})")
    ctl = load_control(None if config is None else os.fspath(config), {k: given.get(k) for k in CONTROL_KEYS})
    fmts = tuple(formats)
    if not fmts or any(f not in ("html", "pdf") for f in fmts):
        raise InputError(f"formats: choose from html, pdf (got {fmts!r})")
    if scheduler is not None and workers is not None:
        raise InputError("workers counts local processes; with a scheduler the cluster's workers run the work")
    cat = _catalogue(catalogue)  # a bad catalogue fails here, before any worker starts
    planes = [_aircraft(a) for a in _many(aircraft)]  # every input is read before anything is written
    if not planes:
        raise InputError("give one or more aircraft")
    base = _read_baseline(baseline, [ac.id for ac in planes], history) if baseline is not None else None
    if scheduler is None:
        folder = make_folder(os.fspath(out))  # a file in the way fails here, before any worker starts
    else:
        from workbench.distributed import check_scheduler
        from workbench.files import check_output

        check_output(os.fspath(out), "--out", folder=True)  # made once the cluster has answered
        check_scheduler(scheduler)
    if progress:
        progress(None, len(planes))

    def done(ac: Aircraft) -> None:
        if progress:
            progress(ac.id, len(planes))

    blocks = [(ac, _display_path(ac.path)) for ac in planes]
    if scheduler is None:
        # Ctrl-C or a failed job terminates every worker (pool.py); each aircraft's files
        # appear as a set (_report_set), so an interrupted run leaves complete reports or none
        entries = map_blocks(
            _report_local, blocks, workers=workers or min(len(blocks), os.cpu_count() or 1, 4),
            initializer=_report_shared, initargs=(cat, fmts, handout, ctl, base, str(folder)),
            progress=lambda block: done(block[0]),
        )
    else:
        # one report date, the command's, whatever the workers' clocks or environment say
        epoch = os.environ.get("SOURCE_DATE_EPOCH") or str(int(time.time()))
        rendered = map_blocks(
            _render_remote, blocks, scheduler=scheduler,
            initializer=_remote_shared, initargs=(cat, fmts, handout, ctl, base, epoch),
            progress=lambda block: done(block[0]),
        )
        folder = make_folder(os.fspath(out))
        entries = [
            (doc, _place(folder, doc["aircraft"], files, payload))
            for doc, files, payload in rendered
        ]
    written = write_index(entries, folder) if (len(entries) > 1 if index is None else index) else None
    return Reports(
        folder=folder,
        files=[files for _doc, files in entries],
        results=[Results(doc, ac, cat) for (doc, _f), ac in zip(entries, planes, strict=True)],
        index=written,
        pdf_errors=sorted({files.pdf_error for _d, files in entries if files.pdf_error}),
    )


def _results_and_control(ac: Aircraft, cat: Catalogue, control: Any, base: Baseline | None) -> tuple[dict, dict]:
    """The aircraft's results document and its title page's document control (with the
    findings changed against the baseline)."""
    from workbench.report.compliance import report_date
    from workbench.report.control import baseline_changes, for_aircraft
    from workbench.results.document import results_document

    doc = results_document(ac, catalogue=cat)
    changes = None
    if base is not None and ac.id in base.documents:
        from workbench.audit import regression as audit_

        changes = baseline_changes(audit_.audit_document(base, [doc], audit_.DEFAULT_TOLERANCE))
    block = for_aircraft(control, ac.id, report_date(), changes, base.description if base is not None else None)
    return doc, block


_KINDS = ("html", "pdf", "handout")
_LOCAL: tuple[Any, ...] = ()  # a local worker's (catalogue, formats, handout, control, baseline, folder)
_SHARED: tuple[Any, ...] = ()  # a Dask worker's (catalogue, formats, handout, control, baseline, date epoch)


def _report_shared(*shared: Any) -> None:
    global _LOCAL
    _LOCAL = shared


def _report_local(block: tuple[Aircraft, str]) -> tuple[dict, ReportFiles]:
    """One aircraft's results and report files, written into the output folder as a set (in a
    worker process of its own when several are written)."""
    ac, input_path = block
    cat, fmts, handout, control, base, out = _LOCAL
    doc, control_block = _results_and_control(ac, cat, control, base)
    return doc, _report_set(doc, cat, Path(out), fmts, handout, input_path, ac, control_block)


def _remote_shared(*shared: Any) -> None:
    global _SHARED
    _SHARED = shared


def _render_remote(block: tuple[Aircraft, str]) -> tuple[dict, Any, dict[str, tuple[str, bytes]]]:
    """On a Dask worker: one aircraft's results document and report files, rendered in a
    private folder and returned as bytes (the worker need not see the output folder)."""
    import dataclasses
    import tempfile

    from workbench.report.compliance import write_report

    ac, input_path = block
    cat, fmts, handout, control, base, epoch = _SHARED
    before = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = epoch  # the report's date is the command's, not the worker's day
    try:
        doc, control_block = _results_and_control(ac, cat, control, base)
        with tempfile.TemporaryDirectory(prefix="workbench-report-") as tmp:
            files = write_report(doc, cat, Path(tmp), fmts, handout, input_path=input_path, aircraft=ac,
                                 control=control_block)
            payload = {k: (p.name, p.read_bytes()) for k in _KINDS if (p := getattr(files, k)) is not None}
    finally:
        if before is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = before
    return doc, dataclasses.replace(files, html=None, pdf=None, handout=None), payload


def _place(out: Path, aircraft_id: str, files: Any, payload: dict[str, tuple[str, bytes]]) -> Any:
    """A worker's rendered files of one aircraft, put in ``out`` as a set."""
    import dataclasses
    import shutil
    import tempfile

    from workbench.files import cannot_write

    try:
        stage = Path(tempfile.mkdtemp(dir=out, prefix=f".{aircraft_id}.", suffix=".partial"))
    except OSError as exc:
        raise cannot_write(out / aircraft_id, exc) from None
    try:
        staged = {}
        for kind, (name, content) in payload.items():
            staged[kind] = stage / name
            try:
                staged[kind].write_bytes(content)
            except OSError as exc:
                raise cannot_write(out / name, exc) from None
        return dataclasses.replace(files, **_move_in(staged, out))
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _move_in(staged: dict[str, Path], out: Path) -> dict[str, Any]:
    """Staged files renamed into ``out`` with signals held: all of them or none."""
    from workbench.files import cannot_write
    from workbench.pool import signals_held

    with signals_held():
        for path in staged.values():
            try:
                os.replace(path, out / path.name)
            except OSError as exc:
                raise cannot_write(out / path.name, exc) from None
    return {k: out / v.name for k, v in staged.items()}


def _report_set(
    doc: dict, cat: Catalogue, out: Path, fmts: tuple[str, ...], handout: bool, input_path: str, ac: Aircraft,
    control: Any,
) -> ReportFiles:
    """One aircraft's report files, written into a staging folder inside ``out`` and moved into
    place together with signals held: an interrupt or a failure leaves all of them or none."""
    import dataclasses
    import shutil
    import tempfile

    from workbench.files import cannot_write
    from workbench.report.compliance import write_report

    try:
        stage = Path(tempfile.mkdtemp(dir=out, prefix=f".{doc['aircraft']}.", suffix=".partial"))
    except OSError as exc:
        raise cannot_write(out / doc["aircraft"], exc) from None
    try:
        files = write_report(doc, cat, stage, fmts, handout, input_path=input_path, aircraft=ac, control=control)
        made = {k: getattr(files, k) for k in _KINDS if getattr(files, k) is not None}
        return dataclasses.replace(files, **_move_in(made, out))
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _display_path(path: str) -> str:
    """The input file as the report shows it: relative to the working folder when inside it,
    so the same clone anywhere gives the same report."""
    p = Path(path).resolve()
    try:
        return p.relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(p)
