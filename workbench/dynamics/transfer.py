"""Transfer functions of the linear models: polynomial and factored (Roskam's standard format).

In the *standard format* every factor equals 1 at s = 0 — ``(s/a + 1)`` for a real root
at ``-a``, ``(s²/ωn² + 2ζs/ωn + 1)`` for a complex pair — so the gain in front is the
zero-frequency gain of a type-0 transfer function (Roskam Part II §8.3). Free
integrators and differentiators are kept as powers of ``s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import signal

from workbench.dynamics.linear_model import LAT_OUTPUTS, LON_OUTPUTS, OUTPUT_UNITS, LinearModel

__all__ = ["TransferFunction", "transfer_function", "from_polynomials", "INPUT_AXIS", "OUTPUTS"]

INPUT_AXIS = {"elevator": "longitudinal", "aileron": "lateral", "rudder": "lateral"}
OUTPUTS = {"longitudinal": LON_OUTPUTS, "lateral": LAT_OUTPUTS}

_REL = 1e-9  # coefficients below this fraction of the largest are round-off


def _trim(p: np.ndarray) -> np.ndarray:
    p = np.atleast_1d(np.asarray(p, dtype=float))
    big = float(np.max(np.abs(p))) if p.size else 0.0
    if big == 0.0:
        return np.array([0.0])
    nz = np.nonzero(np.abs(p) > _REL * big)[0]
    return p[nz[0] :]


def _factors(roots: np.ndarray) -> tuple[int, list[dict[str, Any]]]:
    """Roots -> (number of roots at the origin, standard-format factors)."""
    scale = max(1.0, float(np.max(np.abs(roots)))) if roots.size else 1.0
    origin = 0
    out: list[dict[str, Any]] = []
    for r in sorted(roots, key=lambda z: (abs(z), -z.imag)):
        if abs(r) < 1e-10 * scale:
            origin += 1
        elif abs(r.imag) <= 1e-9 * scale:
            out.append({"type": "first_order", "a": float(-r.real)})
        elif r.imag > 0:
            wn = abs(r)
            out.append({"type": "second_order", "wn": float(wn), "zeta": float(-r.real / wn)})
    return origin, out


def _factor_text(f: dict[str, Any]) -> str:
    if f["type"] == "first_order":
        return f"(s/{f['a']:.5g} + 1)"
    return f"(s²/{f['wn']:.5g}² + 2·{f['zeta']:.4g}·s/{f['wn']:.5g} + 1)"


@dataclass(frozen=True)
class TransferFunction:
    input: str
    output: str
    num: tuple[float, ...]  # highest power first; den is monic
    den: tuple[float, ...]
    units: str

    @property
    def zeros(self) -> np.ndarray:
        return np.roots(self.num) if len(self.num) > 1 else np.array([], dtype=complex)

    @property
    def poles(self) -> np.ndarray:
        return np.roots(self.den)

    @property
    def gain(self) -> float:
        """Ratio of the leading coefficients (the high-frequency gain)."""
        return self.num[0] / self.den[0]

    @property
    def dc_gain(self) -> float | None:
        """G(0); None when a free integrator makes it infinite."""
        if self.den[-1] == 0.0 or abs(self.den[-1]) < 1e-14 * max(abs(c) for c in self.den):
            return None
        return self.num[-1] / self.den[-1]

    def standard_format(self) -> dict[str, Any]:
        nz0, nf = _factors(self.zeros)
        pz0, pf = _factors(self.poles)
        # K such that G = K s^(nz0-pz0) prod(num factors)/prod(den factors)
        k = self.gain
        for f in nf:
            k *= f["a"] if f["type"] == "first_order" else f["wn"] ** 2
        for f in pf:
            k /= f["a"] if f["type"] == "first_order" else f["wn"] ** 2
        power = nz0 - pz0
        s_term = "" if power == 0 else (f"·s^{power}" if power != 1 else "·s")
        if power < 0:
            s_term = "/s" if power == -1 else f"/s^{-power}"
        text = f"{k:.5g}{s_term}"
        if nf:
            text += "·" + "".join(_factor_text(f) for f in nf)
        if pf:
            text += " / [" + "".join(_factor_text(f) for f in pf) + "]"
        return {"gain": k, "s_power": power, "numerator": nf, "denominator": pf, "text": text}

    def as_dict(self) -> dict[str, Any]:
        def pairs(z: np.ndarray) -> list[list[float]]:
            return [[float(x.real), float(x.imag)] for x in sorted(z, key=lambda c: (c.real, -c.imag))]

        return {
            "input": self.input,
            "output": self.output,
            "units": self.units,
            "num": list(self.num),
            "den": list(self.den),
            "zeros": pairs(self.zeros),
            "poles": pairs(self.poles),
            "gain": self.gain,
            "dc_gain": self.dc_gain,
            "standard_format": self.standard_format(),
        }


def from_polynomials(
    num: list[float], den: list[float], input: str = "u", output: str = "y", units: str = ""
) -> TransferFunction:
    """A transfer function from printed polynomials (any scaling; the denominator is made monic)."""
    n, d = _trim(np.array(num, dtype=float)), _trim(np.array(den, dtype=float))
    return TransferFunction(input, output, tuple(float(x) for x in n / d[0]), tuple(float(x) for x in d / d[0]), units)


def transfer_function(model: LinearModel, input: str, output: str) -> TransferFunction:
    """output(s)/input(s) of a canonical model, per rad of control deflection."""
    if input not in model.inputs:
        raise KeyError(input)
    A, B, C, D = model.output(output)
    j = model.inputs.index(input)
    num, den = signal.ss2tf(A, B[:, [j]], C, D[:, [j]])
    num = _trim(num[0])
    if np.all(num == 0):
        num = np.array([0.0])
    units = f"{OUTPUT_UNITS[output]} per rad"
    tf = TransferFunction(
        input, output, tuple(float(x) for x in num / den[0]), tuple(float(x) for x in den / den[0]), units
    )
    if not all(math.isfinite(c) for c in tf.num + tf.den):
        raise ArithmeticError(f"{output}/{input}: non-finite coefficients")
    return tf
