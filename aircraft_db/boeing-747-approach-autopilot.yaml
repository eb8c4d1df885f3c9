# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Boeing 747-200 ("Airplane J") on approach with the textbook's path autopilot modes: a
# glideslope coupler and a localizer coupler (Roskam, "Airplane Flight Dynamics and Automatic
# Flight Controls", Part II, 11.6-11.8; /work/shared/reference/seed-methods.md 1.E.10-1.E.13,
# VC-30, VC-40) around inner attitude loops, and heading hold with a bank-angle inner loop.
#
# The airframe is the approach condition of boeing-747-roskam.yaml, copied unchanged with its
# provenance (below); the autothrottle is that file's (Part II 11.5.3, VC-05) and stays in every
# longitudinal loop set: without speed control this airplane is on the back side of the drag
# curve at C_L 1.76 and a coupler that pitches the nose down when above the beam drives a slow
# real root unstable (the workbench shows it; tests/test_paths.py).
#
# The loops: the glideslope coupler's compensator 10(s + 0.3)/(s + 3), its design gain 10.0
# and the 5 nm slant range are read from the figure OCR of Figs 11.78-11.80 (uncertain: the
# seed notes mark them [OCR-R]); the localizer network 5(s^2 + 0.4 s + 0.2)/(s^2 + 2 s + 1) and
# the design gains 0.0001-0.0002 are OCR readings of p. 864 (uncertain; the gain's units are
# not legible: read here as the coupler gain per foot of range, K_c/R). The inner-loop gains
# (pitch attitude 1.0, roll rate 3.0 deg/(deg/s), bank 2.0 deg/deg, heading 0.25 deg/deg, yaw
# damper 1.0 rad/(rad/s)) are
# representative choices, not the book's (the heading-hold pages are missing). None of these
# loop values could be checked on a source page: they are unverified.
#
# Provenance of the airframe (boeing-747-roskam.yaml):
#   Boeing 747-200 ("Airplane J"), Roskam, "Airplane Flight Dynamics and Automatic Flight Controls",
#   Part I, Appendix B (copyrighted textbook: the numbers only). Three conditions: approach,
#   cruise low, cruise high. Non-dimensional, stability axes, per rad; rate derivatives per
#   q*cbar/2U1, p*b/2U1, r*b/2U1; speed derivatives per (u/U1), thrust C_Txu included.
#   Transcription (numbers only): invrtd/ARO-4050_SP26, pinned per condition because versions differ:
#   approach:    init/B747NonDimFC1.m @ 017dae60c1579fb4c0a7155a26b13f0d735cb197
#   cruise low:  init/B747NonDimFC2.m @ 3280e3d6e2be3291c107cea75285d1fc920cd638
#   cruise high: init/B747NonDimFC3.m @ 3588bd21f0bf3161ffc94b1efa90792ba775b577
#   (as collected in /work/shared/reference/aircraft-data.md section 3.3, checked against the files).
#   Roskam labels the inertias body axes (I_xxB ...): axes: body, rotated by the loader.
#   Sign conflict: Roskam prints C_Lalphadot = +6.7 (approach), +7.0, +8.0; NASA CR-2144 Table IX-2
#   prints -6.7 for the 747 and Etkin & Reid's C_zalphadot = +5.896 means C_Lalphadot ~ -5.9.
#   Roskam's printed (+) sign is kept here, as the source gives it.
#   Hinge-moment derivatives: not given ("???" placeholders in the transcription).
id: boeing-747-approach-autopilot
name: Boeing 747-200 (Roskam Airplane J) approach, path autopilot modes
class: III           # MIL-F-8785C 1.3: large, heavy, low-to-medium-manoeuvrability airplane
basis: [MIL-F-8785C, MIL-STD-1797A, "14 CFR 25", CS-25]
source: Roskam, Airplane Flight Dynamics and Automatic Flight Controls, Part I, Appendix B, Airplane J (via invrtd/ARO-4050_SP26); loops after Part II 11.6-11.8
notes: >-
  UNVERIFIED loop values: the glideslope coupler (10(s + 0.3)/(s + 3), design gain 10, 5 nm) and the
  localizer coupler (5(s^2 + 0.4s + 0.2)/(s^2 + 2s + 1), design gain 0.0001-0.0002 read as per foot
  of range) are OCR readings of Roskam Part II Figs 11.78-11.80 and p. 864 that could not be checked
  on a source page; the inner-loop gains are representative choices. The airframe is
  boeing-747-roskam.yaml's approach condition, unchanged (Roskam's printed + sign of C_Lalphadot kept).
geometry: {S: 5500 ft^2, b: 195.68 ft, cbar: 27.31 ft}
conditions:
  - id: glideslope-hold
    description: sea level, M 0.198, U1 221 ft/s, W 564,000 lb, approach; glideslope coupler at 5 nm
    source: "Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60 | glideslope coupler after Part II Figs 11.78-11.80 (OCR, unverified)"
    phase: PA
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58 lbf/ft^2
    weight: 564000 lbf
    inertia: {axes: body, Ixx: 13.7e+6 slug*ft^2, Iyy: 30.5e+6 slug*ft^2, Izz: 43.1e+6 slug*ft^2, Ixz: 0.83e+6 slug*ft^2}
    trim: {alpha: 8.5 deg, gamma: 0 deg}
    # Autothrottle of Roskam Part II 11.5.3 (Figs 11.39-11.41, eqn 11.21; seed-methods VC-05):
    # W 564,000 lb as here; K_T = (198,000 - 80,571)/0.5 = 234,858 lbf/rad; engine spool-up
    # 5 s; thrust line 6.4 ft below the c.g.; throttle servo 20/(s + 20); speed sensor 1/(s + 1);
    # Ku = 0.02 rad/(ft/s) in the book's negative-feedback sense, so gain -0.02 here.
    # The book's u/dT numerator (0.0033/228.5 per lbf) is 3.95x below X_T = 1/m, which this
    # model uses: the loop is hotter here than in the book (README, tests/test_autothrottle.py).
    controls:
      throttle: {thrust_per_rad: 234858 lbf/rad, spool_up: 5 s, thrust_line_z: 6.4 ft}
    sas:
      - name: autothrottle
        autopilot_mode: autothrottle
        input: u
        surface: throttle
        gain: -0.02 rad/(ft/s)
        actuator: 20 1/s     # throttle servo
        sensor: 1 s          # airspeed sensor lag
      - name: pitch attitude hold
        input: theta
        surface: elevator
        gain: 1.0            # rad/rad: the book's K_theta = -1 deg/deg (chosen: VC-22's cruise -0.5 is too lightly damped)
        actuator: 20 1/s     # Airplane J elevator servo 20/(s + 20) (VC-04, VC-22)
      - name: glideslope coupler
        autopilot_mode: glideslope_hold
        input: glideslope_error   # Gamma = d/R, d above the beam positive
        target: pitch attitude hold
        gain: {value: -10 rad/rad, estimated: "Roskam Pt II Figs 11.78-11.80 design gain 10.0 (OCR, unverified); deg/deg = rad/rad; sign: above the beam commands nose down"}
        compensator: {num: [10, 3], den: [1, 3]}   # 10(s + 0.3)/(s + 3) [OCR-R, unverified]
        beam: {angle: 2.5 deg, distance: 5 nmi}   # 2.5 deg glideslope, 5 nm slant range (the book's case)
    aero: &approach_aero
      CL: 1.76             # C_L1
      CD: 0.2630           # C_D1 (= C_Tx1 in level flight)
      CL_alpha: 5.67
      CD_alpha: 1.13
      Cm_alpha: -1.45
      CL_alphadot: 6.7     # Roskam's printed + sign (see the header: CR-2144 prints -6.7)
      Cm_alphadot: -3.3
      CL_q: 5.65
      Cm_q: -21.4
      CL_u: -0.22
      CD_u: 0
      Cm_u: 0.071
      CTx_u: -0.5523
      CmT_u: 0             # printed 0
      CL_de: 0.36
      CD_de: 0
      Cm_de: -1.4
      CY_beta: -1.08
      Cl_beta: -0.281
      Cn_beta: 0.184
      CY_p: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_p: -0.502
      Cn_p: -0.222
      CY_r: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_r: 0.195
      Cn_r: -0.36
      CY_da: 0
      Cl_da: 0.053
      Cn_da: 0.0083
      CY_dr: 0.179
      Cl_dr: 0
      Cn_dr: -0.113
  - id: heading-hold
    description: sea level, M 0.198, U1 221 ft/s, W 564,000 lb, approach; heading hold over bank hold
    source: "Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60 | heading hold with a bank-angle inner loop (representative gains)"
    phase: PA
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58 lbf/ft^2
    weight: 564000 lbf
    inertia: {axes: body, Ixx: 13.7e+6 slug*ft^2, Iyy: 30.5e+6 slug*ft^2, Izz: 43.1e+6 slug*ft^2, Ixz: 0.83e+6 slug*ft^2}
    trim: {alpha: 8.5 deg, gamma: 0 deg}
    # Autothrottle of Roskam Part II 11.5.3 (Figs 11.39-11.41, eqn 11.21; seed-methods VC-05):
    # W 564,000 lb as here; K_T = (198,000 - 80,571)/0.5 = 234,858 lbf/rad; engine spool-up
    # 5 s; thrust line 6.4 ft below the c.g.; throttle servo 20/(s + 20); speed sensor 1/(s + 1);
    # Ku = 0.02 rad/(ft/s) in the book's negative-feedback sense, so gain -0.02 here.
    # The book's u/dT numerator (0.0033/228.5 per lbf) is 3.95x below X_T = 1/m, which this
    # model uses: the loop is hotter here than in the book (README, tests/test_autothrottle.py).
    controls:
      throttle: {thrust_per_rad: 234858 lbf/rad, spool_up: 5 s, thrust_line_z: 6.4 ft}
    sas:
      - name: autothrottle
        autopilot_mode: autothrottle
        input: u
        surface: throttle
        gain: -0.02 rad/(ft/s)
        actuator: 20 1/s     # throttle servo
        sensor: 1 s          # airspeed sensor lag
      - name: yaw damper
        autopilot_mode: yaw_damper
        input: r
        surface: rudder
        gain: 1.0            # rad/(rad/s): a representative yaw damper (not the book's)
        washout: 3 s
        actuator: 20 1/s
      - name: roll damper
        autopilot_mode: roll_damper
        input: p             # body-axis roll rate: the bank loop's inner rate loop
        surface: aileron
        gain: -3.0           # rad/(rad/s): K_p = 3 deg/(deg/s) (a right roll rate commands left aileron)
        actuator: 20 1/s
      - name: bank angle hold
        input: phi
        surface: aileron
        gain: -2.0           # rad/rad: K_phi = 2 deg/deg (Cl_da > 0: right aileron command rolls right)
        actuator: 20 1/s     # aileron servo 20/(s + 20), as the elevator's
      - name: heading hold
        autopilot_mode: heading_hold
        input: psi           # body heading (directional gyro)
        target: bank angle hold
        gain: -0.25          # rad/rad: K_psi = 0.25 deg of bank per deg of heading error
    aero: *approach_aero
  - id: localizer-hold
    description: sea level, M 0.198, U1 221 ft/s, W 564,000 lb, approach; localizer coupler at 20,000 ft
    source: "Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60 | localizer coupler after Part II p. 864 (OCR, unverified)"
    phase: PA
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58 lbf/ft^2
    weight: 564000 lbf
    inertia: {axes: body, Ixx: 13.7e+6 slug*ft^2, Iyy: 30.5e+6 slug*ft^2, Izz: 43.1e+6 slug*ft^2, Ixz: 0.83e+6 slug*ft^2}
    trim: {alpha: 8.5 deg, gamma: 0 deg}
    # Autothrottle of Roskam Part II 11.5.3 (Figs 11.39-11.41, eqn 11.21; seed-methods VC-05):
    # W 564,000 lb as here; K_T = (198,000 - 80,571)/0.5 = 234,858 lbf/rad; engine spool-up
    # 5 s; thrust line 6.4 ft below the c.g.; throttle servo 20/(s + 20); speed sensor 1/(s + 1);
    # Ku = 0.02 rad/(ft/s) in the book's negative-feedback sense, so gain -0.02 here.
    # The book's u/dT numerator (0.0033/228.5 per lbf) is 3.95x below X_T = 1/m, which this
    # model uses: the loop is hotter here than in the book (README, tests/test_autothrottle.py).
    controls:
      throttle: {thrust_per_rad: 234858 lbf/rad, spool_up: 5 s, thrust_line_z: 6.4 ft}
    sas:
      - name: autothrottle
        autopilot_mode: autothrottle
        input: u
        surface: throttle
        gain: -0.02 rad/(ft/s)
        actuator: 20 1/s     # throttle servo
        sensor: 1 s          # airspeed sensor lag
      - name: yaw damper
        autopilot_mode: yaw_damper
        input: r
        surface: rudder
        gain: 1.0            # rad/(rad/s): a representative yaw damper (not the book's)
        washout: 3 s
        actuator: 20 1/s
      - name: roll damper
        autopilot_mode: roll_damper
        input: p             # body-axis roll rate: the bank loop's inner rate loop
        surface: aileron
        gain: -3.0           # rad/(rad/s): K_p = 3 deg/(deg/s) (a right roll rate commands left aileron)
        actuator: 20 1/s
      - name: bank angle hold
        input: phi
        surface: aileron
        gain: -2.0           # rad/rad: K_phi = 2 deg/deg (Cl_da > 0: right aileron command rolls right)
        actuator: 20 1/s     # aileron servo 20/(s + 20), as the elevator's
      - name: heading hold
        input: psi           # body heading (directional gyro)
        target: bank angle hold
        gain: -0.25          # rad/rad: K_psi = 0.25 deg of bank per deg of heading error
      - name: localizer coupler
        autopilot_mode: localizer_hold
        input: localizer_error   # lambda = d/R (the book's 57.3 d/R deg), d right of the centreline positive
        target: heading hold
        gain: {value: -2 rad/rad, estimated: "Roskam Pt II p. 864 design gains 0.0001-0.0002 (OCR, unverified), read as K_c/R per ft: 1e-4/ft x R 20000 ft = 2 deg/deg"}
        compensator: {num: [5, 2, 1], den: [1, 2, 1]}   # 5(s^2 + 0.4 s + 0.2)/(s^2 + 2 s + 1) [OCR-R, unverified]
        beam: {angle: 2.5 deg, distance: 20000 ft}      # localizer half-width 2.5 deg; slant range chosen
    aero: *approach_aero
