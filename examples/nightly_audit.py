"""Worked example: a nightly audit of the embedded aircraft.

Every night the aircraft are evaluated again and each finding is compared with a baseline:
the results of an accepted run. The first run has no baseline yet: the script makes it from
the same evaluation (``workbench.check`` of every aircraft, ``workbench.write_results``), so
that run's audit finds every finding unchanged; later runs (``--baseline`` the file kept from
an accepted night) report what got worse. Only the documented Python API is used
(``workbench.__all__``):

- ``workbench.embedded_aircraft`` and ``workbench.check``: today's results;
- ``workbench.write_results``: the baseline file (what ``workbench audit --baseline`` reads);
- ``workbench.audit``: every finding against the baseline; the audit document, the JUnit
  XML (for CI), the HTML report and the console summary; the exit code says whether
  anything got worse (0: no; 1: yes), as ``workbench audit``'s does.

Everything is written into ``--out`` (default ``out/nightly``)::

    python examples/nightly_audit.py --out out/nightly
    python examples/nightly_audit.py --out out/nightly --baseline out/nightly/baseline.json
"""

from __future__ import annotations

import argparse
from pathlib import Path

import workbench


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/nightly", help="output folder (made when missing)")
    parser.add_argument("--aircraft", nargs="*", help="aircraft ids or files (default: every embedded aircraft)")
    parser.add_argument("--baseline", help="a results file of an accepted run (default: made from this run)")
    parser.add_argument("--workers", type=int, default=1, help="local processes, one aircraft each")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    aircraft = args.aircraft or workbench.embedded_aircraft()

    baseline = args.baseline
    if baseline is None:  # the first night: today's results are the baseline
        results = [workbench.check(a) for a in aircraft]
        for r in results:
            print(r)
        baseline = workbench.write_results(results, out / "baseline.json")
        print(f"wrote {baseline}")

    audit = workbench.audit(aircraft, baseline, workers=args.workers)
    print(audit.summary(), end="")
    for path in audit.write(json=out / "audit.json", junit=out / "audit.xml", html=out / "audit.html"):
        print(f"wrote {path}")
    return audit.exit_code


if __name__ == "__main__":
    raise SystemExit(main())
