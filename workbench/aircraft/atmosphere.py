"""The ICAO standard atmosphere, in the workbench's internal units.

The numbers come from `ambiance` (ICAO Doc 7488/3, -5 km to 81 km). Altitudes in
aircraft files are pressure altitudes, i.e. geopotential; `ambiance` takes geometric
height, so the altitude is converted first (r0 = 6,356,766 m, the ICAO Earth radius).
Results are in ft, slug/ft^3, ft/s and lbf/ft^2.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from ambiance import Atmosphere

__all__ = ["ISA", "isa"]

_FT = 0.3048
_SLUG_PER_FT3 = 515.378818  # kg/m^3 per slug/ft^3
_PSF = 47.880259  # Pa per lbf/ft^2
_R0 = 6356766.0  # m, ICAO Earth radius for geopotential altitude


@dataclass(frozen=True)
class ISA:
    altitude: float  # ft (geopotential: pressure altitude)
    rho: float  # slug/ft^3
    a: float  # speed of sound, ft/s
    p: float  # static pressure, lbf/ft^2
    T: float  # temperature, K


@lru_cache(maxsize=4096)
def isa(altitude_ft: float) -> ISA:
    """Standard-day properties at the pressure altitude ``altitude_ft`` (ft)."""
    H = altitude_ft * _FT
    atm = Atmosphere(_R0 * H / (_R0 - H))
    return ISA(
        altitude=altitude_ft,
        rho=float(atm.density[0]) / _SLUG_PER_FT3,
        a=float(atm.speed_of_sound[0]) / _FT,
        p=float(atm.pressure[0]) / _PSF,
        T=float(atm.temperature[0]),
    )
