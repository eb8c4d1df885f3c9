# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Boeing 747-200 ("Airplane J"), Roskam, "Airplane Flight Dynamics and Automatic Flight Controls",
# Part I, Appendix B (copyrighted textbook: the numbers only). Three conditions: approach,
# cruise low, cruise high. Non-dimensional, stability axes, per rad; rate derivatives per
# q*cbar/2U1, p*b/2U1, r*b/2U1; speed derivatives per (u/U1), thrust C_Txu included.
# Transcription (numbers only): invrtd/ARO-4050_SP26, pinned per condition because versions differ:
#   approach:    init/B747NonDimFC1.m @ 017dae60c1579fb4c0a7155a26b13f0d735cb197
#   cruise low:  init/B747NonDimFC2.m @ 3280e3d6e2be3291c107cea75285d1fc920cd638
#   cruise high: init/B747NonDimFC3.m @ 3588bd21f0bf3161ffc94b1efa90792ba775b577
# (as collected in /work/shared/reference/aircraft-data.md section 3.3, checked against the files).
# Roskam labels the inertias body axes (I_xxB ...): axes: body, rotated by the loader.
# Sign conflict: Roskam prints C_Lalphadot = +6.7 (approach), +7.0, +8.0; NASA CR-2144 Table IX-2
# prints -6.7 for the 747 and Etkin & Reid's C_zalphadot = +5.896 means C_Lalphadot ~ -5.9.
# Roskam's printed (+) sign is kept here, as the source gives it.
# Hinge-moment derivatives: not given ("???" placeholders in the transcription).
id: boeing-747-roskam
name: Boeing 747-200 (Roskam Airplane J)
class: III           # MIL-F-8785C 1.3: large, heavy, low-to-medium-manoeuvrability airplane
basis: [MIL-F-8785C, MIL-STD-1797A, "14 CFR 25", CS-25]
source: Roskam, Airplane Flight Dynamics and Automatic Flight Controls, Part I, Appendix B, Airplane J (via invrtd/ARO-4050_SP26)
notes: >-
  A close relative of the CR-2144 747 data, not a copy. Roskam prints C_Lalphadot with a +
  sign (CR-2144 and Etkin & Reid imply -); kept as printed. Geometry is CR-2144's (Fig. IX-2);
  the transcription itself gives S 5500 ft^2, span 196 ft and cbar 27.3 ft.
# Taken from CR-2144 Fig. IX-2 (p.213); the Roskam transcription (FC3 file) prints Sref 5500,
# Span 196, Cbar 27.3, consistent with these.
geometry: {S: 5500 ft^2, b: 195.68 ft, cbar: 27.31 ft}
conditions:
  - id: approach
    description: sea level, M 0.198, U1 221 ft/s, W 564,000 lb, approach
    source: Roskam Pt I App. B, 747-200 approach; B747NonDimFC1.m @ 017dae60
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
        input: u
        surface: throttle
        gain: -0.02 rad/(ft/s)
        actuator: 20 1/s     # throttle servo
        sensor: 1 s          # airspeed sensor lag
        autopilot_mode: autothrottle  # Roskam §11.5.3 Fig 11.39 (workbench/data/autopilot_modes.yaml)
    aero:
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
  - id: cruise-low
    description: 20,000 ft, M 0.650, U1 673 ft/s, W 636,636 lb, cruise
    source: Roskam Pt I App. B, 747-200 cruise (low altitude); B747NonDimFC2.m @ 3280e3d6
    phase: CR
    altitude: 20000 ft
    speed: 673 ft/s
    mach: 0.650
    qbar: 287.2 lbf/ft^2
    weight: 636636 lbf
    inertia: &roskam_cruise_inertia {axes: body, Ixx: 18.2e+6 slug*ft^2, Iyy: 33.1e+6 slug*ft^2, Izz: 49.7e+6 slug*ft^2, Ixz: 0.97e+6 slug*ft^2}
    trim: {alpha: 2.5 deg, gamma: 0 deg}
    aero:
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
  - id: cruise-high
    description: 40,000 ft, M 0.900, U1 871 ft/s, W 636,636 lb, cruise
    source: Roskam Pt I App. B, 747-200 cruise (high altitude); B747NonDimFC3.m @ 3588bd21
    phase: CR
    altitude: 40000 ft
    speed: 871 ft/s
    mach: 0.900
    qbar: 222.8 lbf/ft^2
    weight: 636636 lbf
    inertia: *roskam_cruise_inertia      # "same as cruise low" (B747NonDimFC3.m)
    trim: {alpha: 2.4 deg, gamma: 0 deg}
    aero:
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
