# yaml-language-server: $schema=../schemas/aircraft.schema.json
# North American / Ryan Navion, nominal condition (sea level, M 0.158).
# Every number: Teper, "Aircraft Stability and Control Data", NASA CR-96008 (STI TR-176-1),
# April 1969, Section X, Tables X-A to X-E (NTRS 19690022405).
# Transcriptions (numbers only), as collected in /work/shared/reference/aircraft-data.md 3.4:
#   T1: celikgo/galata models/navion/navion-nominal.yaml and models/navion/PROVENANCE.md
#       @ 59d750623596bd17eeee2b70735972ed3c921bf3 (non-dimensional set, inertias);
#   T2: a public transcription (TypeScript referencia.ts of a flight game; repository not
#       identified) with Tables X-A to X-H including the dimensional Tables X-D and X-E.
# Wing area: S = 184 ft^2. Table X-A prints 180 ft^2, Fig. X-1 says 184 ft^2, and the report's
# own dimensional derivatives (Tables X-D, X-E) agree with the non-dimensional ones only with
# 184 ft^2 (with 180 all twenty miss by the same 2.17 %; T2's finding, confirmed in
# aircraft-data.md 3.4). T1 uses 180.
# Axes: stability axes throughout (Teper gives Ixz = 0).
id: navion
name: Navion
class: I             # MIL-F-8785C 1.3: small, light airplane
basis: [MIL-F-8785C, "14 CFR 23", CS-23]
source: NASA CR-96008 (Teper, 1969), Section X, Tables X-A to X-E
notes: >-
  S = 184 ft^2 (Fig. X-1), not the 180 ft^2 of Table X-A: only 184 makes the dimensional and
  non-dimensional tables agree. The aileron sign follows Teper (C_lda = +0.1342); copies based on
  Nelson print -0.134. Phase CR is assigned (the report calls the condition "nominal").
geometry:
  S: {value: 184 ft^2, published: "CR-96008 Fig. X-1 (Table X-A prints 180; see the header)"}
  b: 33.4 ft          # Table X-A
  cbar: 5.7 ft        # Table X-A
# Control travels: FAA Type Certificate Data Sheet A-782 (Navion L-17A), as transcribed by T2:
# elevator 30 up / 20 down, aileron 25 up / 17 down, rudder 23 R / 17 L (deg). Teper's aileron
# and rudder derivatives are per rad of one deflection angle; the mean travels are used.
controls:
  controller: wheel
  elevator: {max_up: 30 deg, max_down: 20 deg}
  aileron: {max: {value: 21 deg, estimated: "mean of 25 up / 17 down (TCDS A-782), taking Teper's delta_a as the mean aileron angle"}}
  rudder: {max: {value: 17 deg, estimated: "the smaller of 23 R / 17 L (TCDS A-782)"}}
conditions:
  - id: nominal
    description: sea level, M 0.158, 176 ft/s, W 2750 lb, c.g. 0.295 cbar, level flight
    source: CR-96008 Table X-A (condition), X-D (longitudinal), X-E (lateral), via T2
    phase: CR            # assigned: nominal level flight, no gear/flaps-down configuration stated
    altitude: 0 ft
    speed: 176 ft/s
    mach: 0.158
    qbar: 36.8 lbf/ft^2
    weight: 2750 lbf
    inertia: &navion_inertia {axes: stability, Ixx: 1048 slug*ft^2, Iyy: 3000 slug*ft^2, Izz: 3530 slug*ft^2, Ixz: 0 slug*ft^2}   # Table X-A (T1 = T2)
    trim: {alpha: 0.6 deg, gamma: 0 deg}
    # The pilot in the loop (Roskam Part II ch. 10, eqns 10.14-10.18, Fig 10.8): an analysis of
    # the compensatory-tracking pilot Y_p = K_p e^(-tau s)(T_lead s + 1)/((T_lag s + 1)(T_N s + 1))
    # closing theta on the elevator and phi on the ailerons; it never enters the graded modes.
    # The pilot parameters are illustrative (the book's tau = 0.1 s), not data of this airplane.
    # gain = -K_p of the book: theta/de < 0 so the pilot's gain is positive here; phi/da > 0.
    pilot:
      - name: pitch attitude
        input: theta
        surface: elevator
        gain: 0.2 rad/rad
        neuromuscular: 0.1 s
        delay: 0.1 s
        delay_model: pade1     # -(s - 20)/(s + 20), eqn 10.17
        damping: 0.35
      - name: bank angle, Pade 1
        input: phi
        surface: aileron
        gain: -0.5 rad/rad
        delay: 0.1 s
        delay_model: pade1
        damping: 0.35
      - name: bank angle, Pade 2
        input: phi
        surface: aileron
        gain: -0.5 rad/rad
        delay: 0.1 s
        delay_model: pade2     # Fig 10.8: first- against second-order Pade
        damping: 0.35
    dimensional:
      axes: stability
      primed: false        # plain L, N; with Ixz = 0 they equal the primed ones
      # Table X-D (T2); X_q, Z_wdot, Z_q are not tabulated: taken as zero
      X_u: -0.0451
      X_w: 0.03607
      X_q: 0
      X_de: 0
      Z_u: -0.3697
      Z_w: -2.0244
      Z_wdot: 0
      Z_q: 0
      Z_de: -28.17
      M_u: 0
      M_w: -0.04997
      M_wdot: -0.005165
      M_q: -2.0767
      M_de: -11.1892
      # Table X-E (T2); Y_p, Y_r not tabulated: taken as zero
      Y_v: -0.2543
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Y_dr: 0.0708 1/s     # per V, as tabulated (the loader multiplies by V)
      L_beta: -15.982
      L_p: -8.402
      L_r: 2.193
      L_da: 28.984
      L_dr: 2.548
      N_beta: 4.495
      N_p: -0.3498
      N_r: -0.7605
      N_da: -0.2218
      N_dr: -4.597
  - id: nominal-ND
    description: the same condition from the non-dimensional Tables X-B and X-C
    source: CR-96008 Table X-A (condition), X-B (longitudinal), X-C (lateral), via T1 and T2
    phase: CR            # assigned, as nominal
    altitude: 0 ft
    speed: 176 ft/s
    mach: 0.158
    qbar: 36.8 lbf/ft^2
    weight: 2750 lbf
    inertia: *navion_inertia
    trim: {alpha: 0.6 deg, gamma: 0 deg}
    aero:
      # Table X-B, stability axes, per rad (T1 = T2)
      CL: 0.41
      CD: 0.05
      CL_alpha: 4.44
      CD_alpha: 0.330
      Cm_alpha: -0.683
      CL_alphadot: 0       # printed 0 (T2)
      Cm_alphadot: -4.36
      CL_q: 0              # not tabulated (Table X-D has no Z_q either): taken as zero
      Cm_q: -9.96
      CL_M: 0              # printed 0 (T2)
      CD_M: 0              # printed 0 (T2)
      Cm_M: 0              # printed 0 (T2)
      # no thrust derivative: CTx_u omitted (thrust independent of speed; reproduces X_u of X-D)
      CL_de: 0.355
      CD_de: 0             # printed 0 (T2)
      Cm_de: {value: -0.870, estimated: "derived from M_de of Table X-D with S = 184 ft^2 (transcription T2)"}
      # Table X-C, stability axes (T1 = T2); C_Yp, C_Yr not tabulated: taken as zero
      CY_beta: -0.564
      Cl_beta: -0.074
      Cn_beta: 0.0701
      CY_p: 0
      Cl_p: -0.410
      Cn_p: -0.0575
      CY_r: 0
      Cl_r: 0.107
      Cn_r: -0.125
      CY_da: 0
      Cl_da: 0.1342        # Teper's sign (Nelson-based copies: -0.134)
      Cn_da: -0.00346
      CY_dr: 0.157
      Cl_dr: 0.0118
      Cn_dr: -0.0717
