# yaml-language-server: $schema=../schemas/aircraft.schema.json
# LTV A-7A Corsair II, flight condition 1 (sea level, M 0.25), clean flexible airplane.
# Every number: Teper, "Aircraft Stability and Control Data", NASA CR-96008 (STI TR-176-1),
# April 1969, Section II, Tables II-A to II-C (NTRS 19690022405).
# Transcription (numbers only): celikgo/galata tests/validation/reference/a7a_fc1.csv,
# models/a7a/PROVENANCE.md and models/a7a/a7a-fc1.yaml
# @ 59d750623596bd17eeee2b70735972ed3c921bf3 (as collected in aircraft-data.md 3.5).
# Teper gives the derivatives about body-fixed centreline axes, primed L', N' (Ixz eliminated).
# Published factors (Tables II-D p.24, II-E p.25, via the csv): SP zeta 0.367, wn 1.76;
# spiral 1/T 0.0462; roll 1/T 1.62; DR zeta 0.237, wn 1.81.
id: a-7a
name: LTV A-7A Corsair II
class: IV            # MIL-F-8785C 1.3: high-manoeuvrability airplane (attack)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-96008 (Teper, 1969), Section II, Tables II-A to II-C
notes: >-
  Flight condition 1 of Teper's nine. The phase is assigned (CR): the transcription calls the
  data set "clean" and names no gear/flaps-down configuration, although sea level at M 0.25 and
  11.2 deg alpha is an approach-like condition.
# Geometry from galata's PROVENANCE.md (S 375 ft^2, b 38.7 ft, cbar 10.8 ft; Table II-A)
geometry: {S: 375 ft^2, b: 38.7 ft, cbar: 10.8 ft}
conditions:
  - id: FC1
    description: sea level, M 0.25, 279 ft/s, W 21,889 lb, clean, trim elevator -7.4 deg
    source: CR-96008 Table II-A (p.21), II-B (p.22), II-C (p.23), via galata a7a_fc1.csv @ 59d75062
    phase: CR            # assigned (clean; see notes)
    altitude: 0 ft
    speed: 279 ft/s
    mach: 0.25
    qbar: 91.5 lbf/ft^2
    weight: 21889 lbf    # Table II-A (m = 680 slug in PROVENANCE.md)
    # Iy, Ixz from PROVENANCE.md; Ix, Iz back-converted from a7a-fc1.yaml (18486.578 and
    # 91599.061 kg*m^2 = 13635 and 67560 slug*ft^2, exact integers)
    inertia: {axes: body, Ixx: 13635 slug*ft^2, Iyy: 58966 slug*ft^2, Izz: 67560 slug*ft^2, Ixz: 2933 slug*ft^2}
    trim: {alpha: 11.2 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table II-B (p.22); X_q, Z_wdot, Z_q are not in the transcription: taken as zero
      X_u: 0.0162
      X_w: -0.0145
      X_q: 0
      X_de: 5.75
      Z_u: -0.0814
      Z_w: -0.779
      Z_wdot: 0
      Z_q: 0
      Z_de: -29.0
      M_u: 0.00201
      M_w: -0.00982
      M_wdot: -0.000286
      M_q: -0.466
      M_de: -5.44
      # Table II-C (p.23); Y_p, Y_r are not tabulated: taken as zero
      Y_v: -0.162
      Y_p: 0
      Y_r: 0
      # Y*_da, Y*_dr per V in 1/s (the csv labels them "1/s2"; galata divides them as
      # accelerations, giving C_Ydr = 0.00085, implausibly small; per V gives C_Ydr = 0.24)
      Y_da: -0.00274 1/s
      Y_dr: 0.0430 1/s
      L_beta: -11.9
      L_p: -2.00
      L_r: 1.18
      L_da: 5.34
      L_dr: 2.22
      N_beta: 1.28
      N_p: -0.0870
      N_r: -0.369
      N_da: 0.402
      N_dr: -1.93
