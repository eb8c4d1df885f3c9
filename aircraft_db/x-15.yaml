# yaml-language-server: $schema=../schemas/aircraft.schema.json
# North American X-15, M 2.0 at 60,000 ft.
# Every number: Heffley & Jewell, "Aircraft Handling Qualities Data", NASA CR-2144 (STI TR-1004-1),
# December 1972, X-15 section (NTRS 19730003312): condition and mass data, longitudinal
# dimensional derivatives ("Page: 131" of the PDF per the transcription) and lateral ones
# ("Page: 135"), notation pages 330-331.
# Transcription (numbers only): buchjyot/Design-of-a-Stability-Augmentation-System-SAS-for-
# Hypersonic-Research-Aircraft-X-15, Code/X15.m @ d695e0af7e00fab3afc2b99c0a8e8b3bcd2e1d6b.
#
# How X15.m's variables are read here (CR-2144 conventions, aircraft-data.md section 2):
# - XuS, ZuS, MuS are CR-2144's starred X_u*, Z_u*, M_u* (1/s, 1/s, 1/(s ft)), used as they are.
#   X15.m multiplies them by (1 - Ixz^2/(Ix Iz)) ("star to regular"), which confuses the starred
#   (thrust/Mach-inclusive) speed derivatives with primed moments; that factor is NOT applied.
# - LbS, NbS, LpS, ... are CR-2144's primed L', N' (1/s^2, 1/s): primed: true. X15.m instead
#   treats them as unprimed and adds the Ixz coupling itself (L + (Ixz/Ix) N, without the
#   1/(1 - Ixz^2/(Ix Iz)) factor); that is not followed here. CR-2144's lateral tables are primed.
# - Yda, YdrS are per V (1/s, CR-2144's starred Y*_delta): written "... 1/s".
# - Zwdot, Zq, Mwdot are 0 in X15.m (its unit comments "[1/sec^2]", "[1/sec]" are wrong: Z_wdot is
#   dimensionless, Z_q ft/s, M_wdot 1/ft); X_q is not in the file: 0.
# - Yb = -246.0 ft/s^2 = Y_v * V (-0.127 * 1936), a check, not used.
# - Body axes: X15.m builds its matrices with u0 = 1936 cos(4 deg), i.e. body axes at alpha 4 deg.
id: x-15
name: North American X-15
class: IV            # MIL-F-8785C 1.3: high-manoeuvrability airplane (research airplane, assigned)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-2144 (Heffley & Jewell, 1972), X-15 section (via buchjyot/...X-15 Code/X15.m @ d695e0af)
notes: >-
  Dimensional set, body axes, starred speed derivatives and primed L', N' as CR-2144 tabulates
  them; the transcription's own "star to regular" factor and Ixz-coupling terms are not applied
  (see the header). No published modal results were located. Pilot station Lxp 18.8 ft,
  Lzp -2.2 ft; impact pressure Qc 703 psf; c.g. 0.22 cbar (X15.m).
geometry: {S: 200 ft^2, b: 22.36 ft, cbar: 10.27 ft}     # X15.m (CR-2144)
conditions:
  - id: M2-60kft
    description: 60,000 ft, M 2.0, 1936 ft/s, W 15,560 lb
    source: CR-2144 X-15 tables (PDF pp.114, 131, 135 per X15.m), via X15.m @ d695e0af
    phase: CR            # assigned (CR-2144 names no phase; clean, not gear/flaps down)
    altitude: 60000 ft
    speed: 1936 ft/s     # V_T; X15.m's u0 = 1936 cos(4 deg) is the body-axis component
    mach: 2.0
    qbar: 424 lbf/ft^2
    weight: 15560 lbf
    inertia: {axes: body, Ixx: 3650 slug*ft^2, Iyy: 80000 slug*ft^2, Izz: 82000 slug*ft^2, Ixz: 590 slug*ft^2}
    trim: {alpha: 4 deg, gamma: 0 deg}    # X15.m: alpha 4 deg, "steady level flight", theta0 = 4 deg
    dimensional:
      axes: body
      primed: true
      X_u: -0.00871        # XuS = X_u* (starred), 1/s
      X_w: -0.0190
      X_q: 0               # not in X15.m: taken as zero
      X_de: 6.24           # ft/s^2/rad
      Z_u: -0.0117         # ZuS = Z_u*, 1/s
      Z_w: -0.311
      Z_wdot: 0            # 0 in X15.m
      Z_q: 0               # 0 in X15.m
      Z_de: -89.2          # ft/s^2/rad
      M_u: 0.000471        # MuS = M_u*, 1/(s ft)
      M_w: -0.00673
      M_wdot: 0            # 0 in X15.m
      M_q: -0.182
      M_de: -9.8           # 1/s^2
      Y_v: -0.127          # 1/s
      Y_p: 0               # 0 in X15.m
      Y_r: 0               # 0 in X15.m
      Y_da: -0.00498 1/s   # Y*_da per V
      Y_dr: 0.0426 1/s     # Y*_dr per V
      L_beta: -2.36        # L'_beta (X15.m LbS)
      L_p: -1.02
      L_r: 0.103
      L_da: 28.7
      L_dr: 5.38
      N_beta: 11.1         # N'_beta (X15.m NbS)
      N_p: -0.00735
      N_r: -0.186
      N_da: 0.993
      N_dr: -6.9
