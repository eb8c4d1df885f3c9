"""Minimum control speeds against closed forms of a constructed twin, VMCL / VMCL-2, the
pedal force at VMC, the engine-out table, and the civil records that define or limit them.

The constructed twin is the Cessna 310 approach file with three changes that decouple the
steady straight-flight equations (stability axes, p = r = 0): alpha 0, CY_dr = 0, Cn_da = 0,
and jet engines of constant thrust T. Wings level the side-force row then gives beta = 0 and
the yawing-moment row gives, by hand,

    delta_r = -N / (qbar S b Cn_dr),   N = |y| T (1 + k)   (k: drag_yaw_factor),

so the rudder-limited minimum control speed at sea level is

    V = sqrt(2 N / (rho S b |Cn_dr| delta_r,max)).

That formula is typed here from the equations, not from the workbench, and holds for any
number of failed engines (their moments add).
"""

from __future__ import annotations

import math

import pytest
from conftest import DB

from workbench.aircraft.atmosphere import isa
from workbench.aircraft.loader import parse_aircraft
from workbench.catalogue.context import condition_context as context
from workbench.catalogue.grading import evaluate_record
from workbench.catalogue.records import load_catalogue
from workbench.metrics.registry import DECLARED, compute_metrics
from workbench.modes.analysis import analyse_condition
from workbench.report.compliance import _env, engine_out_view
from workbench.results.document import condition_results

KT = 1.6878099  # ft/s per kt
RHO0 = isa(0.0).rho
S, B, CN_DR, DR_MAX = 175.0, 36.9, 0.1152, math.radians(27.0)
C310 = (DB / "cessna-310.yaml").read_text()
CIVIL = ("14 CFR 23", "14 CFR 25", "CS-23", "CS-25")

# a bank toward the live engine this small makes the "bank allowed" speeds the wings-level one
# (the gravity term it adds moves the speed by ~1e-8 relative)
TINY_BANK = "0.000001 deg"


def _twin(engines: list[tuple[str, float, float]], k: float, rudder_extra: str = "") -> str:
    t = C310
    start = t.index("engines:\n")
    end = t.index("engine_out:")
    rows = "".join(f"  - {{id: \"{i}\", y: {y} ft, thrust: {T} lbf}}\n" for i, y, T in engines)
    t = t[:start] + "engines:\n" + rows + t[end:]
    t = t.replace("engine_out: {drag_yaw_factor: 0.0}", f"engine_out: {{drag_yaw_factor: {k}, bank_max: {TINY_BANK}}}")
    t = t.replace(
        'rudder: {max: {value: 27 deg, published: "JSBSim c310.xml description citing NASA TN D-4983"}}',
        f"rudder: {{max: 27 deg{rudder_extra}}}",
    )
    approach = t.index("  - id: approach")
    head, tail = t[:approach], t[approach:]
    tail = tail.replace(
        'trim: {alpha: {value: 6.6 deg, estimated: "from JSBSim\'s alpha schedule of CL_de, CL_alphadot, CL_q (aircraft-data-2.md 3.2)"}, gamma: 0 deg}',
        "trim: {alpha: 0 deg, gamma: 0 deg}",
        1,
    )
    tail = tail.replace("      CY_dr: 0.230\n", "      CY_dr: 0.0\n", 1).replace(
        "      Cn_da: -0.0676     # printed +0.0676, Roskam sign -\n", "      Cn_da: 0.0\n", 1
    )
    assert "alpha: 0 deg" in tail and "CY_dr: 0.0" in tail and "Cn_da: 0.0" in tail
    return head + tail


def _closed_form_kt(moment: float, dr_max: float = DR_MAX) -> float:
    return math.sqrt(2 * moment / (RHO0 * S * B * CN_DR * dr_max)) / KT  # sea level: EAS = TAS


def _run(text: str, cid: str = "approach"):
    ac = parse_aircraft(text, "twin.yaml")
    ca = analyse_condition(ac, ac.condition(cid))
    cache: dict = {}
    return ca, cache, compute_metrics(ca, cache)


TWIN = [("left", -5.83, 900.0), ("right", 5.83, 900.0)]


@pytest.mark.parametrize("k", [0.0, 0.25])
def test_vmc_of_the_constructed_twin_is_the_closed_form(k):
    """Kills the failed engine's drag factor mutated from (1 + k) to (1 - k): with k = 0.25 that
    would give sqrt(0.75/1.25) = 0.775 of the speed."""
    _, _, met = _run(_twin(TWIN, k))
    want = _closed_form_kt(5.83 * 900.0 * (1 + k))
    assert met["engine_out.vmc_wings_level"].value == pytest.approx(want, rel=1e-9)
    assert met["engine_out.vmc_rudder"].value == pytest.approx(want, rel=1e-6)
    assert met["engine_out.vmcl"].value == pytest.approx(want, rel=1e-6)  # approach (PA): VMCL is VMC here
    # the wings-level trim at the condition's own speed, by hand
    qSb = 0.5 * RHO0 * (82 * KT) ** 2 * S * B
    N = -5.83 * 900.0 * (1 + k)  # the left engine's lost thrust yaws the nose left (N < 0)
    assert met["engine_out.phi0.delta_r"].value == pytest.approx(math.degrees(-N / (qSb * -CN_DR)), rel=1e-6)
    assert met["engine_out.phi0.beta"].value == pytest.approx(0.0, abs=1e-9)


def test_drag_factor_scales_vmc_as_the_square_root():
    _, _, m0 = _run(_twin(TWIN, 0.0))
    _, _, m1 = _run(_twin(TWIN, 0.44))
    assert m1["engine_out.vmc_wings_level"].value / m0["engine_out.vmc_wings_level"].value == pytest.approx(1.2)


FOUR = [("1", -12.0, 900.0), ("2", -5.83, 900.0), ("3", 5.83, 900.0), ("4", 12.0, 900.0)]


def test_vmcl_2_fails_the_outboard_then_the_inboard_engine_on_the_same_side():
    ca, cache, met = _run(_twin(FOUR, 0.1))
    assert cache["eo"]["engine"].id == "1" and cache["eo"]["second"].id == "2"
    assert met["engine_out.vmcl"].value == pytest.approx(_closed_form_kt(12.0 * 900 * 1.1), rel=1e-6)
    assert met["engine_out.vmcl_2"].value == pytest.approx(_closed_form_kt((12.0 + 5.83) * 900 * 1.1), rel=1e-6)


def test_vmcl_2_needs_three_engines_and_vmcl_an_approach_configuration():
    _, _, met = _run(_twin(TWIN, 0.0))
    assert met["engine_out.vmcl_2"].value is None and "three or more engines" in met["engine_out.vmcl_2"].reason
    _, _, cruise = _run(C310, "cruise")
    assert cruise["engine_out.vmc"].value is not None
    assert cruise["engine_out.vmcl"].value is None and "phase CR" in cruise["engine_out.vmcl"].reason


def test_pedal_force_at_vmc_is_at_the_travel_limited_speed():
    """Feel 6 lbf/deg: the full 27 deg of rudder at the travel-limited VMC needs 162 lbf (over the
    150 lbf of 23.149(e)); the governing VMC is then the 150 lbf one, 25 deg of rudder."""
    text = _twin(TWIN, 0.0, rudder_extra=", feel: {force_per_deflection: 6 lbf/deg}")
    ca, _, met = _run(text)
    assert met["engine_out.pedal_force_at_vmc"].value == pytest.approx(6.0 * 27.0, rel=1e-6)
    assert met["engine_out.vmc_pedal_force"].value == pytest.approx(
        _closed_form_kt(5.83 * 900.0, math.radians(25.0)), rel=1e-6
    )
    assert met["engine_out.vmc"].value == pytest.approx(met["engine_out.vmc_pedal_force"].value)
    cat = load_catalogue()
    f = evaluate_record(cat.record("14 CFR 23.149(e)"), "pass-fail", context(ca, met), "14 CFR 23")
    assert f["status"] == "fail" and f["value"] == pytest.approx(162.0, rel=1e-6)


def test_no_civil_record_grades_the_bank_at_the_analysed_speed():
    cat = load_catalogue()
    for doc in CIVIL:
        for r in cat.records(doc):
            used = {c.metric for case in r.all_cases() for conds in case.levels.values() for c in conds}
            assert "engine_out.bank" not in used, r.id
            assert "engine_out.pedal_force" not in used, r.id  # the force at the analysed speed
            assert "engine_out.time_to_bank_20" not in used, r.id  # the symmetric roll


def test_definitions_are_reported_and_never_pass():
    ca, _, met = _run(C310)
    cat = load_catalogue()
    ctx = context(ca, met)
    seen = 0
    for doc in CIVIL:
        for r in cat.records(doc):
            if r.kind != "definition":
                continue
            assert r.metrics and r.metrics[0] in DECLARED
            f = evaluate_record(r, "pass-fail", ctx, doc)
            assert f["status"] in ("not-evaluated", "not-applicable"), (r.id, f["status"])
            seen += 1
    assert seen == 8  # 23.149(a), 25.149(b), (f), (g), each in 14 CFR and CS
    f = evaluate_record(cat.record("14 CFR 23.149(a)"), "pass-fail", ctx, "14 CFR 23")
    assert f["status"] == "not-evaluated" and f["definition"] is True
    assert f["value"] == pytest.approx(71.70, abs=0.005) and f["unit"] == "kt"


def test_vref_not_below_vmcl():
    text = C310.replace("engine_out: {drag_yaw_factor: 0.0}", "engine_out: {drag_yaw_factor: 0.0}\nspeeds: {VREF: 80 kt}")
    ca, _, met = _run(text)
    assert met["engine_out.vref_over_vmcl"].value == pytest.approx(80.0 / met["engine_out.vmcl"].value, rel=1e-6)
    cat = load_catalogue()
    # a Part 25 record evaluated on the twin's numbers: 80 kt over a 71.7 kt VMCL passes
    f = evaluate_record(cat.record("14 CFR 25.125(b)(2)(i)(B)"), "pass-fail", context(ca, met), "14 CFR 25")
    assert f["status"] == "pass"


def test_the_report_carries_the_engine_out_table():
    """The Cessna 310 numbers of issue 12: VMC 71.7 kt with 5 deg of bank, 92.2 kt wings level,
    -38.4 deg of rudder wings level against 27 deg of travel."""
    ac = parse_aircraft(C310, "c310.yaml")
    cond = condition_results(analyse_condition(ac, ac.condition("approach")), load_catalogue())
    view = engine_out_view(cond)
    assert view is not None
    speeds = {r["metric"]: r for r in view["speeds"]}
    assert speeds["engine_out.vmc_rudder"]["value"] == pytest.approx(71.70, abs=0.005)
    assert speeds["engine_out.vmc_wings_level"]["value"] == pytest.approx(92.21, abs=0.005)
    assert speeds["engine_out.vmcl"]["unit"] == "kt"
    level = view["trims"][0]
    assert level["delta_r"]["value"] == pytest.approx(-38.40, abs=0.005)
    assert level["rudder_fraction"] == pytest.approx(38.40 / 27.0, abs=0.001)
    html = _env().get_template("engine_out.html.j2").render(c={"engine_out_view": view})
    assert "Engine out" in html and "71.7" in html and "92.21" in html and "-38.4" in html
    assert "VMCL-2 needs three or more engines" in html


def _with_speed(text: str, kt: float) -> str:
    approach = text.index("  - id: approach")
    head, tail = text[:approach], text[approach:]
    assert "    speed: 82 kt\n" in tail
    return head + tail.replace("    speed: 82 kt\n", f"    speed: {kt!r} kt\n", 1)


def test_the_model_rescaled_in_speed_is_the_model_built_at_that_speed():
    """engine_out.model_at_speed against the lateral model the workbench builds from the same
    non-dimensional derivatives, density and alpha at the other speed (sea level)."""
    from workbench.metrics.engine_out import model_at_speed

    ca, _, _ = _run(C310)
    other, _, _ = _run(_with_speed(C310, 71.5))
    scaled = model_at_speed(ca.models["lateral"], other.models["lateral"].V)
    assert scaled.A == pytest.approx(other.models["lateral"].A, rel=1e-9, abs=1e-12)
    assert scaled.B == pytest.approx(other.models["lateral"].B, rel=1e-9, abs=1e-12)


def test_roll_away_from_the_dead_engine_at_vmcl_by_hand():
    """25.149(h)(3) on the constructed twin (wings level: beta 0, and the rolling-moment row
    gives delta_a = -Cl_dr delta_r / Cl_da with delta_r at full travel at VMCL): the roll is the
    full-aileron response, from rest, to the aileron left beyond that deflection toward the
    live (right) engine, through the model built at VMCL."""
    from workbench.aircraft.blocks import Surface
    from workbench.metrics.roll import roll_response

    ca, _, met = _run(_twin(TWIN, 0.0))
    vmcl = met["engine_out.vmcl"].value
    dr = -DR_MAX  # the left engine out: full rudder, -27 deg in Roskam's sign (Cn_dr < 0)
    assert met["engine_out.phi0.delta_r"].value < 0
    da = -0.0192 * dr / 0.172
    at_vmcl, _, _ = _run(_with_speed(_twin(TWIN, 0.0), vmcl))
    lat = at_vmcl.models["lateral"]
    # positive aileron (Roskam: Cl_da > 0) rolls right wing down, toward the live engine
    assert lat.B[1, 0] > 0
    step = Surface.model_construct(max=math.radians(16.0) - da, rate_limit=None, actuator=None)
    want = roll_response(lat, step, 1.0).time_to(20.0)
    assert met["engine_out.time_to_bank_20_at_vmcl"].value == pytest.approx(want, rel=1e-6)
    # the aileron used by the trim is not available: slower than the symmetric roll at VMCL
    full = roll_response(lat, Surface.model_construct(max=math.radians(16.0), rate_limit=None, actuator=None), 1.0)
    assert met["engine_out.time_to_bank_20_at_vmcl"].value > full.time_to(20.0)


def test_engine_out_roll_reversal_is_the_slower_direction():
    """23.157(a)/(b): in each direction; the twin's trim aileron is positive (toward the live
    engine), so rolling toward the dead engine has the whole travel plus the trim deflection
    to undo, and rolling toward the live engine has travel minus it: the latter is slower."""
    from workbench.aircraft.blocks import Surface
    from workbench.metrics.roll import roll_response

    ca, cache, met = _run(_twin(TWIN, 0.0))
    da = math.radians(met["engine_out.phi0.delta_a"].value)
    assert da > 0
    lat = ca.models["lateral"]
    toward_live = roll_response(lat, Surface.model_construct(max=math.radians(16.0) - da), 1.0).time_to(60.0)
    toward_dead = roll_response(lat, Surface.model_construct(max=math.radians(16.0) + da), -1.0).time_to(60.0)
    assert toward_live > toward_dead
    assert met["engine_out.time_reverse_30"].value == pytest.approx(toward_live, rel=1e-9)
