# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Autopilot modes of Roskam Part II chapter 11 on "Airplane J" (Boeing 747-200), the worked
# examples VC-24 (altitude hold), VC-26 (Mach hold) and VC-28 (automatic flare) of
# /work/shared/reference/seed-methods.md, each a condition with its loops (tests/test_altitude_mach_hold.py, tests/test_flare.py).
#
# Airframe data: copied from boeing-747-roskam.yaml, with its provenance -- Roskam, "Airplane
# Flight Dynamics and Automatic Flight Controls", Part I, Appendix B (copyrighted textbook: the
# numbers only). Non-dimensional, stability axes, per rad; rate derivatives per q*cbar/2U1;
# speed derivatives per (u/U1), thrust C_Txu included.
# Transcription (numbers only): invrtd/ARO-4050_SP26, pinned per condition because versions differ:
#   approach:    init/B747NonDimFC1.m @ 017dae60c1579fb4c0a7155a26b13f0d735cb197
#   cruise low:  init/B747NonDimFC2.m @ 3280e3d6e2be3291c107cea75285d1fc920cd638
#   cruise high: init/B747NonDimFC3.m @ 3588bd21f0bf3161ffc94b1efa90792ba775b577
# (as collected in /work/shared/reference/aircraft-data.md section 3.3, checked against the files).
# Roskam labels the inertias body axes (I_xxB ...): axes: body, rotated by the loader.
# Sign conflict: Roskam prints C_Lalphadot = +6.7 (approach), +7.0, +8.0; NASA CR-2144 Table IX-2
# prints -6.7 for the 747 and Etkin & Reid's C_zalphadot = +5.896 means C_Lalphadot ~ -5.9.
# Roskam's printed (+) sign is kept here, as the source gives it.
#
# The loops (Roskam Part II ch. 11; gain = -K_textbook, the workbench's positive-feedback
# convention, workbench/dynamics/sas.py). What is the book's and what is chosen here:
#   - elevator servo 20/(s + 20): the book's for Airplane J (Fig 11.26, VC-04/VC-22).
#   - pitch-attitude hold K_theta = -0.5 deg/deg (book, VC-22): gain 0.5.
#   - VC-24 altitude hold: K_h = -0.02 deg/ft [OCR-R, read uncertainly] -> gain +0.02 deg/ft;
#     lead-lag (s + 0.1)(s + 0.4)/((s + 2)(s + 3)) (Fig 11.38, book). The book's flight
#     condition is not in the pages at hand: cruise low is used (the lower phugoid damping of
#     the two cruise conditions, zeta 0.03, the case the book names: "airplanes with low
#     phugoid damping").
#   - VC-26 Mach hold, "high-altitude cruise": cruise high; compensator
#     ((s + 1.5)/1.5)(4/(s + 4)) (book); design gain 20.0 [OCR], read here as 20 rad of
#     elevator per unit Mach with the sign that holds the speed (speed up -> trailing edge up):
#     gain -20. At 20 deg/Mach the uncompensated loop would have > 30 dB of gain margin and no
#     need of the compensator the book adds (tests/test_altitude_mach_hold.py, tests/test_flare.py).
#   - VC-28 flare: U1 = 221 ft/s, 2.5 deg glideslope, touchdown 1,100 ft past the transmitter
#     at t = 4 tau (book): tau = 1.659 s (workbench/dynamics/flare.py). The book's landing
#     condition is the approach condition's data (sea level, U1 221 ft/s), here trimmed on the
#     glideslope (gamma -2.5 deg) instead of level, without the autothrottle. The flare
#     coupler senses hdot through (s + 1/tau)/s (the law's h/tau term; 1/tau = 0.6029 1/s,
#     the book's "design gain 0.6020" [OCR] is this number or near it) and commands the
#     attitude hold's reference; coupler gains K_c = 0.1 and 1.0 deg/(ft/s) (book) -> gains
#     -0.1 and -1.0 deg/(ft/s).
id: boeing-747-autopilot
name: Boeing 747-200 (Roskam Airplane J), autopilot modes
class: III           # MIL-F-8785C 1.3: large, heavy, low-to-medium-manoeuvrability airplane
basis: [MIL-F-8785C, MIL-STD-1797A, "14 CFR 25", CS-25]
source: Roskam, Airplane Flight Dynamics and Automatic Flight Controls, Part I, Appendix B, Airplane J (via invrtd/ARO-4050_SP26); loops from Part II chapter 11
notes: >-
  Airframe data as boeing-747-roskam (Roskam prints C_Lalphadot with a + sign; kept). The
  loops reproduce Roskam Part II ch. 11 examples: altitude hold with the lead-lag fix (VC-24),
  Mach hold with its compensator (VC-26), the automatic flare coupler (VC-28). Book gains in
  the workbench's sign (gain = -K_textbook). The altitude-hold condition of the book is not
  known (cruise low used); the Mach-hold gain unit (rad per unit Mach) is read, not printed;
  the flare's landing condition is the approach data trimmed on a 2.5 deg glideslope.
geometry: {S: 5500 ft^2, b: 195.68 ft, cbar: 27.31 ft}
conditions:
  - id: altitude-hold-uncompensated
    description: 20,000 ft, M 0.650, cruise; altitude hold h -> elevator, K_h -0.02 deg/ft, no lead-lag (Roskam Fig 11.37)
    source: Roskam Pt I App. B, 747-200 cruise (low altitude); B747NonDimFC2.m @ 3280e3d6; loop Pt II Fig 11.37 (VC-24)
    phase: CR
    altitude: 20000 ft
    speed: 673 ft/s
    mach: 0.650
    qbar: 287.2 lbf/ft^2
    weight: 636636 lbf
    inertia: &roskam_cruise_inertia {axes: body, Ixx: 18.2e+6 slug*ft^2, Iyy: 33.1e+6 slug*ft^2, Izz: 49.7e+6 slug*ft^2, Ixz: 0.97e+6 slug*ft^2}
    trim: {alpha: 2.5 deg, gamma: 0 deg}
    sas:
      - name: altitude hold
        autopilot_mode: altitude_hold
        input: h
        surface: elevator
        gain: 0.02 deg/ft    # K_h = -0.02 deg/ft [OCR-R]: h above the reference -> nose down
        actuator: 20 1/s     # elevator servo 20/(s + 20)
    aero: &cruise_low_aero
      CL: 0.40
      CD: 0.0250
      CL_alpha: 4.4
      CD_alpha: 0.20
      Cm_alpha: -1.00
      CL_alphadot: 7.0     # Roskam's printed + sign (see the header)
      Cm_alphadot: -4.0
      CL_q: 6.6
      Cm_q: -20.5
      CL_u: 0.13
      CD_u: 0
      Cm_u: 0.013
      CTx_u: -0.055
      CmT_u: 0             # printed 0
      CL_de: 0.32
      CD_de: 0
      Cm_de: -1.30
      CY_beta: -0.90
      Cl_beta: -0.160
      Cn_beta: 0.160
      CY_p: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_p: -0.340
      Cn_p: -0.026
      CY_r: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_r: 0.130
      Cn_r: -0.280
      CY_da: 0
      Cl_da: 0.013
      Cn_da: 0.0018
      CY_dr: 0.120
      Cl_dr: 0.008
      Cn_dr: -0.100
  - id: altitude-hold
    description: 20,000 ft, M 0.650, cruise; altitude hold with the lead-lag (s + 0.1)(s + 0.4)/((s + 2)(s + 3)) (Roskam Fig 11.38)
    source: Roskam Pt I App. B, 747-200 cruise (low altitude); B747NonDimFC2.m @ 3280e3d6; loop Pt II Fig 11.38 (VC-24)
    phase: CR
    altitude: 20000 ft
    speed: 673 ft/s
    mach: 0.650
    qbar: 287.2 lbf/ft^2
    weight: 636636 lbf
    inertia: *roskam_cruise_inertia
    trim: {alpha: 2.5 deg, gamma: 0 deg}
    sas:
      - name: altitude hold
        autopilot_mode: altitude_hold
        input: h
        surface: elevator
        gain: 0.02 deg/ft
        actuator: 20 1/s
        compensator: {num: [1, 0.5, 0.04], den: [1, 5, 6]}   # (s + 0.1)(s + 0.4)/((s + 2)(s + 3))
    aero: *cruise_low_aero
  - id: altitude-hold-attitude
    description: 20,000 ft, M 0.650, cruise; altitude hold commanding a pitch-attitude hold (remedy 1 of Roskam 11.5.2)
    source: Roskam Pt I App. B, 747-200 cruise (low altitude); B747NonDimFC2.m @ 3280e3d6; loops Pt II 11.5.1-11.5.2
    phase: CR
    altitude: 20000 ft
    speed: 673 ft/s
    mach: 0.650
    qbar: 287.2 lbf/ft^2
    weight: 636636 lbf
    inertia: *roskam_cruise_inertia
    trim: {alpha: 2.5 deg, gamma: 0 deg}
    sas:
      - name: attitude hold
        input: theta
        surface: elevator
        gain: 0.5            # K_theta = -0.5 deg/deg (VC-22)
        actuator: 20 1/s
      - name: altitude hold
        autopilot_mode: altitude_hold
        input: h
        target: attitude hold
        gain: -0.02 deg/ft   # chosen (the book's |K_h|): h below the reference -> theta_ref up
    aero: *cruise_low_aero
  - id: mach-hold-uncompensated
    description: 40,000 ft, M 0.900, cruise; Mach hold through the elevator, no compensator (Roskam Fig 11.46)
    source: Roskam Pt I App. B, 747-200 cruise (high altitude); B747NonDimFC3.m @ 3588bd21; loop Pt II 11.5.3.3 (VC-26)
    phase: CR
    altitude: 40000 ft
    speed: 871 ft/s
    mach: 0.900
    qbar: 222.8 lbf/ft^2
    weight: 636636 lbf
    inertia: *roskam_cruise_inertia      # "same as cruise low" (B747NonDimFC3.m)
    trim: {alpha: 2.4 deg, gamma: 0 deg}
    sas:
      - name: mach hold
        autopilot_mode: mach_hold
        input: mach
        surface: elevator
        gain: -20            # rad of elevator per unit Mach (design gain 20.0 [OCR]; unit read, see the header)
        actuator: 20 1/s
    aero: &cruise_high_aero
      CL: 0.52
      CD: 0.0450
      CL_alpha: 5.5
      CD_alpha: 0.50
      Cm_alpha: -1.60
      CL_alphadot: 8.0     # Roskam's printed + sign (see the header)
      Cm_alphadot: -9.0
      CL_q: 7.8
      Cm_q: -25.5
      CL_u: -0.23
      CD_u: 0.22
      Cm_u: -0.09
      CTx_u: -0.950        # as transcribed. Suspect: the other two conditions have C_Txu ~ -2.2 C_Tx1
                           # (-0.5523, -0.055), which here would be ~ -0.095; with -0.950 the phugoid
                           # splits into two real roots (with -0.095: wn 0.035, zeta 0.29, near CR-2144 FC10)
      CmT_u: 0             # printed 0
      CL_de: 0.30
      CD_de: 0
      Cm_de: -1.20
      CY_beta: -0.90
      Cl_beta: -0.095
      Cn_beta: 0.210
      CY_p: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_p: -0.320
      Cn_p: 0.020
      CY_r: 0              # printed 0 in the transcription (Roskam gives no value)
      Cl_r: 0.200
      Cn_r: -0.330
      CY_da: 0
      Cl_da: 0.014
      Cn_da: -0.0028
      CY_dr: 0.060
      Cl_dr: 0.005
      Cn_dr: -0.095
  - id: mach-hold
    description: 40,000 ft, M 0.900, cruise; Mach hold with the compensator ((s + 1.5)/1.5)(4/(s + 4)) (Roskam Figs 11.47-11.48)
    source: Roskam Pt I App. B, 747-200 cruise (high altitude); B747NonDimFC3.m @ 3588bd21; loop Pt II 11.5.3.3 (VC-26)
    phase: CR
    altitude: 40000 ft
    speed: 871 ft/s
    mach: 0.900
    qbar: 222.8 lbf/ft^2
    weight: 636636 lbf
    inertia: *roskam_cruise_inertia
    trim: {alpha: 2.4 deg, gamma: 0 deg}
    sas:
      - name: mach hold
        autopilot_mode: mach_hold
        input: mach
        surface: elevator
        gain: -20
        actuator: 20 1/s
        compensator: {num: [4, 6], den: [1.5, 6]}   # ((s + 1.5)/1.5)(4/(s + 4))
    aero: *cruise_high_aero
  - id: flare
    description: sea level, U1 221 ft/s, on a 2.5 deg glideslope; automatic flare coupler K_c 0.1 deg/(ft/s) on a pitch-attitude hold (Roskam 11.7.3)
    source: Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60; flare Pt II eqns 11.33-11.42, Figs 11.84-11.85 (VC-28)
    phase: L
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58 lbf/ft^2
    weight: 564000 lbf
    inertia: &roskam_approach_inertia {axes: body, Ixx: 13.7e+6 slug*ft^2, Iyy: 30.5e+6 slug*ft^2, Izz: 43.1e+6 slug*ft^2, Ixz: 0.83e+6 slug*ft^2}
    trim: {alpha: 8.5 deg, gamma: -2.5 deg}   # on the glideslope (the approach condition is level)
    sas:
      - name: attitude hold
        input: theta
        surface: elevator
        gain: 0.5
        actuator: 20 1/s
      - name: flare coupler
        autopilot_mode: flare
        input: hdot
        target: attitude hold
        gain: -0.1 deg/(ft/s)      # K_c = 0.1 deg/(ft/s): sinking faster than the law -> theta_ref up
        compensator: {proportional_integral: 0.6029 1/s}   # (s + 1/tau)/s: hdot + h/tau, tau 1.6586 s
        flare: {glideslope: 2.5 deg, touchdown_distance: 1100 ft, touchdown_time: 4}   # Roskam eqns 11.33-11.42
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
  - id: flare-high-gain
    description: sea level, U1 221 ft/s, on a 2.5 deg glideslope; flare coupler K_c 1.0 deg/(ft/s) (Roskam Fig 11.85)
    source: Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60; flare Pt II eqns 11.33-11.42, Figs 11.84-11.85 (VC-28)
    phase: L
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58 lbf/ft^2
    weight: 564000 lbf
    inertia: *roskam_approach_inertia
    trim: {alpha: 8.5 deg, gamma: -2.5 deg}
    sas:
      - name: attitude hold
        input: theta
        surface: elevator
        gain: 0.5
        actuator: 20 1/s
      - name: flare coupler
        autopilot_mode: flare
        input: hdot
        target: attitude hold
        gain: -1.0 deg/(ft/s)
        compensator: {proportional_integral: 0.6029 1/s}
        flare: {glideslope: 2.5 deg, touchdown_distance: 1100 ft, touchdown_time: 4}
    aero: *approach_aero
