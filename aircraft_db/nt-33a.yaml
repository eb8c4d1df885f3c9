# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Calspan NT-33A variable-stability airplane, flight condition 1 (power approach).
# Every number: Heffley & Jewell, "Aircraft Handling Qualities Data", NASA CR-2144
# (STI TR-1004-1), December 1972, Section II (NTRS 19730003312); transcription
# celikgo/galata tests/validation/reference/nt33a_fc1.csv @ efba587b.
# The same condition is given twice: FC1 from the dimensional Tables II-3 and II-7
# (body axes, starred X_u*, Z_u*, M_u*, primed L', N'), FC1-ND from the non-dimensional
# Table II-1 (stability axes) with the body-axis inertias of Table II-2.
id: nt-33a
name: Calspan NT-33A
class: IV            # MIL-F-8785C 1.3: trainer for Class IV (T-33 derivative)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-2144 (Heffley & Jewell, 1972), Section II, Tables II-1 to II-8
geometry: {S: 234.8 ft^2, b: 37.54 ft, cbar: 6.72 ft}       # Table II-2 header, p.22
conditions:
  - id: FC1
    description: sea level, M 0.204, power approach, 1.4 Vs, full flaps, gear down, c.g. 0.26 cbar
    source: CR-2144 Table II-2 (p.22), II-3 (p.23), II-7 (p.27)
    phase: PA
    altitude: 0 ft
    speed: 228 ft/s
    mach: 0.204
    qbar: 61.7 lbf/ft^2
    weight: 11800 lbf
    inertia: &nt33_inertia {axes: body, Ixx: 12700 slug*ft^2, Iyy: 20700 slug*ft^2, Izz: 32001 slug*ft^2, Ixz: 480 slug*ft^2}
    trim: {alpha: 2.2 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table II-3 (p.23); X_q is blank in the report and taken as zero
      X_u: -0.0391
      X_w: 0.0815
      X_q: 0
      X_de: 0.516
      Z_u: -0.248
      Z_w: -0.936
      Z_wdot: 0.0
      Z_q: 0.0
      Z_de: -13.4
      M_u: 0.000318
      M_w: -0.00827
      M_wdot: -0.00152
      M_q: -0.694
      M_de: -4.19
      # Table II-7 (p.27); Y_p, Y_r and Y_da are blank (C_Yp = C_Yr = C_Yda = 0)
      Y_v: -0.125
      Y_p: 0
      Y_r: 0
      Y_dr: 0.0295 1/s        # printed as Y*_dr, per V
      L_beta: -5.49
      L_p: -2.03
      L_r: 0.641
      L_da: 6.01
      L_dr: -0.0125
      N_beta: 0.667
      N_p: -0.116
      N_r: -0.207
      N_da: 0.0286
      N_dr: -1.24
  - id: FC1-ND
    description: the same condition from the non-dimensional Table II-1
    source: CR-2144 Table II-1 (p.21), II-2 (p.22)
    phase: PA
    altitude: 0 ft
    speed: 228 ft/s
    mach: 0.204
    qbar: 61.7 lbf/ft^2
    weight: 11800 lbf
    inertia: *nt33_inertia
    trim: {alpha: 2.2 deg, gamma: 0 deg}
    aero:
      # Table II-1; blank entries (C_Lq, C_Lalphadot, speed and C_Yp, C_Yr, C_Yda terms) are zero
      CL: 0.813
      CD: 0.135
      CL_alpha: 5.22
      CD_alpha: 0.54
      Cm_alpha: -0.401
      CL_alphadot: 0
      Cm_alphadot: -5.0
      CL_q: 0
      Cm_q: -10.0
      CL_u: 0
      CD_u: 0
      Cm_u: 0
      CL_de: 0.34
      Cm_de: -0.89
      CY_beta: -0.72
      Cl_beta: -0.127
      Cn_beta: 0.049
      CY_p: 0
      Cl_p: -0.57
      Cn_p: -0.045
      CY_r: 0
      Cl_r: 0.20
      Cn_r: -0.16
      Cl_da: 0.14
      Cn_da: -0.009
      CY_dr: 0.17
      Cl_dr: -0.002
      Cn_dr: -0.073
