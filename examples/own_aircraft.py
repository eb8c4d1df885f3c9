"""Worked example: your own aircraft, from an empty folder to a compliance report.

The script writes an aircraft file from scratch (a two-seat trainer whose derivatives are
rounded numbers of the order of a Cessna 172's, Roskam Part I: illustrative, not a real
type), then uses only the documented Python API (``workbench.__all__``):

1. ``workbench.load_aircraft``: the file validated, in internal units;
2. ``workbench.check``: every condition graded against the catalogue; the findings and the
   metrics as pandas DataFrames, a condition's modes;
3. ``workbench.sweep``: the cruise condition over a speed range;
4. ``workbench.report``: the HTML compliance report.

Everything is written into ``--out`` (default ``out/own_aircraft``)::

    python examples/own_aircraft.py --out out/own_aircraft
"""

from __future__ import annotations

import argparse
from pathlib import Path

import workbench

#: the aircraft file, as a user writes it: every number with its unit (pint spellings)
AIRCRAFT = """\
id: my-trainer
name: Example two-seat trainer
class: I                      # MIL-F-8785C 1.3: small, light airplane
basis: [MIL-F-8785C, "14 CFR 23"]
source: illustrative numbers for the workbench's worked example (rounded, of the order of a Cessna 172's)
geometry: {S: 160 ft^2, b: 33 ft, cbar: 5 ft}
controls:
  controller: wheel
  elevator: {max_up: 25 deg, max_down: 20 deg}
  aileron: {max: 18 deg}
  rudder: {max: 16 deg}
conditions:
  - id: cruise
    description: 5,000 ft, 110 kt TAS, 2,300 lb, level flight
    phase: CR
    altitude: 5000 ft
    speed: 110 kt
    weight: 2300 lbf
    inertia: &inertia {axes: body, Ixx: 950 slug*ft^2, Iyy: 1350 slug*ft^2, Izz: 1970 slug*ft^2, Ixz: 0 slug*ft^2}
    trim: {alpha: 1 deg, gamma: 0 deg}
    aero: &aero
      CL: 0.41
      CD: 0.032
      CL_alpha: 4.6
      CD_alpha: 0.13
      Cm_alpha: -0.89
      CL_alphadot: 1.7
      Cm_alphadot: -5.2
      CL_q: 3.9
      Cm_q: -12.4
      CL_u: 0
      CD_u: 0
      Cm_u: 0
      CL_de: 0.43
      Cm_de: -1.28
      CY_beta: -0.31
      Cl_beta: -0.089
      Cn_beta: 0.065
      CY_p: -0.037
      Cl_p: -0.47
      Cn_p: -0.03
      CY_r: 0.21
      Cl_r: 0.096
      Cn_r: -0.099
      CY_da: 0
      Cl_da: 0.178
      Cn_da: -0.053
      CY_dr: 0.187
      Cl_dr: 0.0147
      Cn_dr: -0.0657
  - id: approach
    description: sea level, 65 kt, 2,300 lb, flaps as in cruise (the example keeps one data set)
    phase: PA
    altitude: 0 ft
    speed: 65 kt
    weight: 2300 lbf
    inertia: *inertia
    trim: {alpha: 8 deg, gamma: 0 deg}
    aero:
      <<: *aero
      CL: 1.0
      CD: 0.09
"""

SHOWN = ["condition", "requirement", "status", "level", "value", "unit", "margin"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/own_aircraft", help="output folder (made when missing)")
    parser.add_argument("--points", type=int, default=41, help="speeds of the cruise sweep")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    path = out / "my-trainer.yaml"
    path.write_text(AIRCRAFT, encoding="utf-8")
    aircraft = workbench.load_aircraft(path)

    results = workbench.check(aircraft)
    print(results)
    findings = results.findings_frame()
    graded = findings[findings.status.isin(["pass", "fail"])]
    print(f"\n{len(graded)} graded findings (of {len(findings)}):")
    print(graded[SHOWN].to_string(index=False, max_colwidth=40, float_format="{:.4g}".format))
    metrics = results.metrics_frame()
    print("\nsome metrics of the cruise condition:")
    wanted = ["short_period.wn", "short_period.zeta", "phugoid.zeta", "dutch_roll.zeta", "roll.tau", "cap"]
    rows = metrics[(metrics.condition == "cruise") & metrics.metric.isin(wanted)]
    print(rows[["metric", "value", "unit"]].to_string(index=False, float_format="{:.4g}".format))
    print("\nmodes of the cruise condition:")
    print(results.condition("cruise").modes_frame().to_string(index=False, float_format="{:.4g}".format))
    results.write_json(out / "my-trainer.json")

    sweep = workbench.sweep(aircraft, "cruise", f"speed=80kt:140kt:{args.points}")
    print(f"\n{sweep}")
    for path_written in sweep.write(json=out / "my-trainer-sweep.json", report=out):
        print(f"wrote {path_written}")

    made = workbench.report(aircraft, out)
    print(f"wrote {made.files[0].html}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
