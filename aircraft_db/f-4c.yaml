# yaml-language-server: $schema=../schemas/aircraft.schema.json
# McDonnell F-4C Phantom II, power approach.
# Every number: Heffley & Jewell, "Aircraft Handling Qualities Data", NASA CR-2144 (STI TR-1004-1),
# December 1972, Section IV: Figure IV-1 (printed p.63: configuration, weight, body-axis inertias)
# and Table IV-1 (printed p.70: non-dimensional derivatives, stability axes) (NTRS 19730003312).
# Transcription (numbers only): celikgo/galata tests/validation/reference/f4c_power_approach.csv
# and models/f4c/PROVENANCE.md @ 59d750623596bd17eeee2b70735972ed3c921bf3.
# Configuration: two aft AIM-7 missiles, 20 % internal fuel, full flaps with BLC, gear down,
# c.g. 0.291 cbar; trim stabilator delta_s = -9.1 deg. The stabilator derivatives are written as
# the elevator (de) derivatives.
# Geometry: S 530 ft^2 and cbar 16 ft come from a NASA F-4C MASCOT example (NTRS 19950004810),
# not from CR-2144, and are marked estimated; the span used is CR-2144's own b = 38.67 ft
# (Fig. IV-2) instead of the MASCOT example's 38.7 ft.
id: f-4c
name: McDonnell F-4C Phantom II
class: IV            # MIL-F-8785C 1.3: high-manoeuvrability airplane (fighter)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-2144 (Heffley & Jewell, 1972), Section IV, Fig. IV-1 and Table IV-1
notes: >-
  Reference area and chord are not from CR-2144 (NASA MASCOT example); span from CR-2144
  Fig. IV-2. CR-2144 prints no dynamic pressure for this condition in the transcription: the ISA
  sea-level value is used (about 62.9 psf, which makes W/(qS) = 0.996 against the printed C_L .915).
geometry:
  S: {value: 530 ft^2, estimated: "NASA F-4C MASCOT geometry example (NTRS 19950004810), via galata f4c PROVENANCE.md; not in CR-2144"}
  b: {value: 38.67 ft, published: "CR-2144 Fig. IV-2 (the MASCOT example gives 38.7 ft)"}
  cbar: {value: 16 ft, estimated: "NASA F-4C MASCOT geometry example (NTRS 19950004810), via galata f4c PROVENANCE.md; not in CR-2144"}
conditions:
  - id: power-approach
    description: sea level, 230 ft/s (136 kt), power approach, full flaps with BLC, gear down
    source: CR-2144 Fig. IV-1 (p.63), Table IV-1 (p.70), via galata f4c_power_approach.csv @ 59d75062
    phase: PA
    altitude: 0 ft
    speed: 230 ft/s
    mach: {value: 0.2060, estimated: "derived from 230 ft/s and the sea-level speed of sound (galata csv)"}
    # qbar: not in the transcription; the loader uses the ISA value
    weight: 33196 lbf
    inertia: {axes: body, Ixx: 23668 slug*ft^2, Iyy: 117500 slug*ft^2, Izz: 133723 slug*ft^2, Ixz: 2177 slug*ft^2}   # Fig. IV-1
    trim: {alpha: 11.7 deg, gamma: 0 deg}
    aero:
      # Table IV-1 (p.70), stability axes, per rad; rate derivatives per non-dimensional rate
      CL: 0.915
      CD: 0.242
      CL_alpha: 2.8
      CD_alpha: 0.555
      Cm_alpha: -0.098
      CL_alphadot: 0       # not in Table IV-1: taken as zero
      Cm_alphadot: -0.95
      CL_q: 0              # not in Table IV-1: taken as zero
      Cm_q: -2.0
      CL_u: 0              # speed derivatives not in Table IV-1: taken as zero
      CD_u: 0
      Cm_u: 0
      # no thrust derivative: CTx_u omitted (thrust independent of speed)
      CL_de: 0.24          # C_Ldelta_s (stabilator)
      CD_de: -0.14         # C_Ddelta_s
      Cm_de: -0.322        # C_mdelta_s
      CY_beta: -0.655
      Cl_beta: -0.156
      Cn_beta: 0.199
      CY_p: 0              # not in Table IV-1: taken as zero
      Cl_p: -0.272
      Cn_p: -0.013
      CY_r: 0              # not in Table IV-1: taken as zero
      Cl_r: 0.205
      Cn_r: -0.320
      CY_da: -0.0355
      Cl_da: 0.057
      Cn_da: -0.0041
      CY_dr: 0.124
      Cl_dr: -0.0009
      Cn_dr: -0.072
