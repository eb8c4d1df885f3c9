# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Boeing 747-100, NASA CR-2144 Section IX, flight conditions 1 to 10.
# Every number: Heffley & Jewell, "Aircraft Handling Qualities Data", NASA CR-2144
# (STI TR-1004-1), December 1972, Section IX (NTRS 19730003312).
# Transcriptions used (numbers only), as collected in /work/shared/reference/aircraft-data.md 3.2:
#   A: a public transcription (Python file engine/hypotheses/end-of-flight/sim/cr2144_747.py;
#      repository not identified) of Tables IX-3 (p.229), IX-4 (p.230) and IX-8 (p.234) and
#      Fig. IX-2 (p.213). Its author corrected three misreads by rebuilding the printed roots.
#   B: an independent copy of FC10 longitudinal (agrees with A in all 13 entries).
#   C: the "flightsim" audit, which confirms Table IX-2 and Tables IX-3/IX-4/IX-8 for the FCs it used.
#   D: aeronauty/Aircraft-Flight-Mechanics _build/jupyter_execute/Linearisation/StateSpaceExample.py
#      @ 18a478686768693a8f891c9d53f0a2180a53741d (Table IX-2, FC2 non-dimensional).
# FC1..FC10 come from the dimensional tables: body axes, starred X_u*, Z_u*, M_u* (thrust and
# Mach effects included), primed L', N' (Ixz already eliminated), Y*_dr per V in 1/s, control
# derivatives per rad. FC2-ND is the same condition as FC2 from the non-dimensional Table IX-2
# (stability axes) with Table IX-2's stability-axis inertias.
# Phases: CR-2144 gives flight conditions, not MIL-F-8785C flight phases; every phase below is
# assigned (FC1 and FC2, low speed at sea level in approach configuration: PA; the others CR).
# Pilot station (not used by the loader): LXP 86.0 ft, LZP -10.0 ft (Table IX-3, every FC, via C).
id: boeing-747-100
name: Boeing 747-100
class: III           # MIL-F-8785C 1.3: large, heavy, low-to-medium-manoeuvrability airplane
basis: [MIL-F-8785C, MIL-STD-1797A, "14 CFR 25", CS-25]
source: NASA CR-2144 (Heffley & Jewell, 1972), Section IX, Tables IX-2, IX-3, IX-4, IX-8
notes: >-
  FC1-FC10 from the dimensional Tables IX-3/IX-4/IX-8 (body axes, starred, primed); FC2-ND from
  the non-dimensional Table IX-2 (stability axes), which has no drag-speed or thrust derivatives,
  so its phugoid is not comparable with FC2's. Flight phases are assigned, not from the report.
geometry: {S: 5500 ft^2, b: 195.68 ft, cbar: 27.31 ft}      # Fig. IX-2 (p.213), via A
# Controls and engines: CR-2144 gives neither control travels nor engine positions (a gap noted
# in aircraft-data.md section 4). The values below are stated estimates, shown as such in reports.
# No aileron travel is given: CR-2144 does not say what angle its L'da, N'da are per (wheel or an
# equivalent aileron/spoiler angle), and 20 deg of a typical aileron would give a 747 an
# implausible 10 s to 30 deg of bank. Roll performance is therefore not evaluated.
controls:
  controller: wheel
  rudder:
    max: {value: 25 deg, estimated: "typical transport rudder travel; not in CR-2144"}
engines:             # four JT9D-7 (CR-2144); positions and thrust estimated
  - {id: "1", y: {value: -69 ft, estimated: "0.70 of the semi-span (195.68/2 ft)"}, thrust: {value: 45000 lbf, estimated: "JT9D-7 take-off rating, about 45,000 lbf (public engine data)"}}
  - {id: "2", y: {value: -39 ft, estimated: "0.40 of the semi-span"}, thrust: {value: 45000 lbf, estimated: "JT9D-7 take-off rating"}}
  - {id: "3", y: {value: 39 ft, estimated: "0.40 of the semi-span"}, thrust: {value: 45000 lbf, estimated: "JT9D-7 take-off rating"}}
  - {id: "4", y: {value: 69 ft, estimated: "0.70 of the semi-span"}, thrust: {value: 45000 lbf, estimated: "JT9D-7 take-off rating"}}
engine_out: {drag_yaw_factor: {value: 0.1, estimated: "windmilling-fan drag, a typical 10 % of the thrust moment"}}
conditions:
  - id: FC1
    description: h 0 ft, M 0.198, V 221 ft/s TAS, W 564,032 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: PA            # assigned (CR-2144 names no phase): sea-level low-speed approach condition
    altitude: 0 ft
    speed: 221 ft/s
    mach: 0.198
    qbar: 58.1 lbf/ft^2
    weight: 564032 lbf
    inertia: &i747_light {axes: body, Ixx: 1.42e+7 slug*ft^2, Iyy: 3.23e+7 slug*ft^2, Izz: 4.54e+7 slug*ft^2, Ixz: 870050 slug*ft^2}   # Table IX-3, slug*ft^2 (printed .142e8, .323e8, .454e8)
    trim: {alpha: 8.50 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.0209
      X_w: 0.122
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 0.959
      Z_u: -0.202
      Z_w: -0.512
      Z_wdot: 0.0334
      Z_q: -6.22
      Z_de: -6.42
      M_u: 0.000117
      M_w: -0.00177
      M_wdot: -0.000246
      M_q: -0.357
      M_de: -0.378
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0890
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0148 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -1.33
      L_p: -0.975
      L_r: 0.327
      L_da: 0.227
      L_dr: 0.0636
      N_beta: 0.168
      N_p: -0.166
      N_r: -0.217
      N_da: 0.0264
      N_dr: -0.151
  - id: FC2
    description: h 0 ft, M 0.249, V 278 ft/s TAS, W 564,032 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: PA            # assigned (CR-2144 names no phase): sea-level low-speed approach condition
    altitude: 0 ft
    speed: 278 ft/s
    mach: 0.249
    qbar: 92.2 lbf/ft^2
    weight: 564032 lbf
    inertia: *i747_light
    trim: {alpha: 5.70 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.0108
      X_w: 0.106
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 0.971
      Z_u: -0.150
      Z_w: -0.613
      Z_wdot: 0.0338
      Z_q: -7.58
      Z_de: -9.73
      M_u: 0.000181
      M_w: -0.00193
      M_wdot: -0.000240
      M_q: -0.437
      M_de: -0.574
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0997
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0182 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -1.63
      L_p: -1.10
      L_r: 0.198
      L_da: 0.318
      L_dr: 0.110
      N_beta: 0.247
      N_p: -0.125
      N_r: -0.229
      N_da: 0.0300
      N_dr: -0.233
  - id: FC3
    description: h 0 ft, M 0.450, V 502 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 0 ft
    speed: 502 ft/s
    mach: 0.450
    qbar: 300 lbf/ft^2
    weight: 636636 lbf
    inertia: &i747_heavy {axes: body, Ixx: 1.82e+7 slug*ft^2, Iyy: 3.31e+7 slug*ft^2, Izz: 4.97e+7 slug*ft^2, Ixz: 970056 slug*ft^2}   # Table IX-3, slug*ft^2 (printed .182e8, .331e8, .497e8)
    trim: {alpha: 3.10 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00499
      X_w: 0.0743
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 1.18
      Z_u: -0.0807
      Z_w: -0.736
      Z_wdot: 0.0297
      Z_q: -10.4
      Z_de: -21.8
      M_u: 0.000146
      M_w: -0.00262
      M_wdot: -0.000221
      M_q: -0.699
      M_de: -1.40
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.143
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0226 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -3.19
      L_p: -1.12
      L_r: 0.379
      L_da: 0.229
      L_dr: 0.254
      N_beta: 0.810
      N_p: -0.0706
      N_r: -0.246
      N_da: 0.0285
      N_dr: -0.614
  - id: FC4
    description: h 0 ft, M 0.650, V 726 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 0 ft
    speed: 726 ft/s
    mach: 0.650
    qbar: 626 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 0.0 deg, gamma: 0 deg}   # printed "0."
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00777
      X_w: 0.0345
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 0.0           # printed "0."
      Z_u: -0.126
      Z_w: -0.963
      Z_wdot: 0.0293
      Z_q: -12.8
      Z_de: -32.4
      M_u: -0.000199
      M_w: -0.00239
      M_wdot: -0.000228
      M_q: -0.925
      M_de: -2.07
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.197
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0213 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -5.45
      L_p: -1.47
      L_r: 0.256
      L_da: 0.372
      L_dr: 0.318
      N_beta: 1.82
      N_p: -0.0214
      N_r: -0.344
      N_da: 0.0371
      N_dr: -0.970
  - id: FC5
    description: h 20,000 ft, M 0.500, V 518 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 20000 ft
    speed: 518 ft/s
    mach: 0.500
    qbar: 170 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 6.80 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00247
      X_w: 0.0782
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 2.02
      Z_u: -0.0679
      Z_w: -0.433
      Z_wdot: 0.0157
      Z_q: -6.39
      Z_de: -16.9
      M_u: 0.000247
      M_w: -0.00170
      M_wdot: -0.000125
      M_q: -0.421
      M_de: -1.09
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0822
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0131 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -2.05
      L_p: -0.652
      L_r: 0.376
      L_da: 0.128
      L_dr: 0.148
      N_beta: 0.419
      N_p: -0.0701
      N_r: -0.140
      N_da: 0.0177
      N_dr: -0.391
  - id: FC6
    description: h 20,000 ft, M 0.650, V 674 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 20000 ft
    speed: 674 ft/s
    mach: 0.650
    qbar: 298 lbf/ft^2   # as transcribed; M 0.65 at 20,000 ft gives 287.7 (Roskam: 287.2): 298 may be a misread
                         # of 288. Not used by the dimensional model (it only sets rho = 2 qbar/V^2).
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 2.50 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00280
      X_w: 0.0482
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 1.15
      Z_u: -0.0832
      Z_w: -0.539
      Z_wdot: 0.0156
      Z_q: -8.09
      Z_de: -26.4
      M_u: 0.885e-4
      M_w: -0.00190
      M_wdot: -0.000155
      M_q: -0.535
      M_de: -1.69
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.104
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0142 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -2.96
      L_p: -0.804
      L_r: 0.317
      L_da: 0.210
      L_dr: 0.211
      N_beta: 0.923
      N_p: -0.0531
      N_r: -0.193
      N_da: 0.0199
      N_dr: -0.616
  - id: FC7
    description: h 20,000 ft, M 0.800, V 830 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 20000 ft
    speed: 830 ft/s
    mach: 0.800
    qbar: 436 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 0.0 deg, gamma: 0 deg}   # printed "0."
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00643
      X_w: 0.0253
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 0.0           # printed "0."
      Z_u: -0.0941
      Z_w: -0.624
      Z_wdot: 0.0144
      Z_q: -9.98
      Z_de: -32.7
      M_u: -0.000222
      M_w: -0.00153
      M_wdot: -0.000212
      M_q: -0.659
      M_de: -2.08
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.120
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.0124 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -4.12
      L_p: -0.974
      L_r: 0.292
      L_da: 0.310
      L_dr: 0.183
      N_beta: 1.62
      N_p: -0.0157
      N_r: -0.232
      N_da: 0.0127
      N_dr: -0.922
  - id: FC8
    description: h 40,000 ft, M 0.700, V 678 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 40000 ft
    speed: 678 ft/s
    mach: 0.700
    qbar: 135 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 7.30 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: 0.00187
      X_w: 0.0263
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 1.93
      Z_u: -0.0696
      Z_w: -0.292
      Z_wdot: 0.00704
      Z_q: -4.32
      Z_de: -15.1
      M_u: 0.000259
      M_w: -0.00101
      M_wdot: -0.905e-4
      M_q: -0.284
      M_de: -0.970
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0488
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.00777 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -1.45
      L_p: -0.404
      L_r: 0.312
      L_da: 0.0964
      L_dr: 0.115
      N_beta: 0.404
      N_p: -0.0366
      N_r: -0.0963
      N_da: 0.00875
      N_dr: -0.331
  - id: FC9
    description: h 40,000 ft, M 0.800, V 774 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 40000 ft
    speed: 774 ft/s
    mach: 0.800
    qbar: 177 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 4.60 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.00276
      X_w: 0.0389
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 1.44
      Z_u: -0.0650
      Z_w: -0.317
      Z_wdot: 0.00556
      Z_q: -5.16
      Z_de: -17.9
      M_u: 0.000193
      M_w: -0.00105
      M_wdot: -0.000116
      M_q: -0.339
      M_de: -1.16
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0558
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.00729 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -3.05        # out of trend (FC8 -1.45, FC10 -1.32) but kept as printed: reproduces the
                           # printed FC9 factors and agrees with Etkin & Reid's C_lbeta -0.2797 (aircraft-data.md 3.2)
      L_p: -0.465
      L_r: 0.388
      L_da: 0.143
      L_dr: 0.153
      N_beta: 0.598
      N_p: -0.0316
      N_r: -0.115
      N_da: 0.00775
      N_dr: -0.475
  - id: FC10
    description: h 40,000 ft, M 0.900, V 871 ft/s TAS, W 636,636 lb
    source: CR-2144 Table IX-3 (p.229), IX-4 (p.230), IX-8 (p.234), via transcription A
    phase: CR            # assigned (CR-2144 names no phase)
    altitude: 40000 ft
    speed: 871 ft/s
    mach: 0.900
    qbar: 224 lbf/ft^2
    weight: 636636 lbf
    inertia: *i747_heavy
    trim: {alpha: 2.40 deg, gamma: 0 deg}
    dimensional:
      axes: body
      primed: true
      # Table IX-4 (p.230), body axes; X_u, Z_u, M_u are the starred X_u*, Z_u*, M_u*
      X_u: -0.0200
      X_w: 0.0159
      X_q: 0               # no X_q column in Table IX-4: taken as zero
      X_de: 0.781
      Z_u: -0.0424
      Z_w: -0.401
      Z_wdot: 0.00614
      Z_q: -6.71
      Z_de: -18.6
      M_u: -0.623e-4
      M_w: -0.00190
      M_wdot: -0.000160
      M_q: -0.401
      M_de: -1.22
      # Table IX-8 (p.234), body axes, primed L', N'; no Y_p, Y_r or Y_da columns
      Y_v: -0.0606
      Y_p: 0               # no Y_p column in Table IX-8: taken as zero
      Y_r: 0               # no Y_r column in Table IX-8: taken as zero
      Y_dr: 0.00464 1/s       # printed Y*_dr, per V (the loader multiplies by V)
      L_beta: -1.32
      L_p: -0.459
      L_r: 0.280
      L_da: 0.186
      L_dr: 0.100
      N_beta: 0.971
      N_p: 0.00284
      N_r: -0.141
      N_da: -0.00611
      N_dr: -0.442
  - id: FC2-ND
    description: FC2 (sea level, 165 KTAS, W 564,000 lb) from the non-dimensional Table IX-2
    source: CR-2144 Table IX-2 (p.217, power approach), via D; flight condition as FC2 (Table IX-3)
    phase: PA            # assigned, as FC2
    altitude: 0 ft
    speed: 278 ft/s      # Table IX-3 FC2 (Table IX-2 prints 165 KTAS = 278.5 ft/s)
    mach: 0.249
    qbar: 92.2 lbf/ft^2
    weight: 564032 lbf   # Table IX-3 FC2 (Table IX-2 rounds to 564,000 lb)
    # Table IX-2 stability-axis inertias (= the FC2 body inertias rotated by 5.7 deg)
    inertia: {axes: stability, Ixx: 1.43e+7 slug*ft^2, Iyy: 3.23e+7 slug*ft^2, Izz: 4.53e+7 slug*ft^2, Ixz: -2.23e+6 slug*ft^2}
    trim: {alpha: 5.70 deg, gamma: 0 deg}
    aero:
      # Table IX-2, stability axes, per rad; rate derivatives per q*cbar/2V, p*b/2V, r*b/2V
      CL: 1.11
      CD: 0.102
      CL_alpha: 5.70
      CD_alpha: 0.66
      Cm_alpha: -1.26
      CL_alphadot: -6.7    # printed -6.7 (Roskam prints +6.7 for the 747; E&R's C_zalphadot agrees with -)
      Cm_alphadot: -3.2
      CL_q: 5.40
      Cm_q: -20.8
      CL_M: -0.81          # per unit Mach (the loader forms CL_u = M * CL_M)
      CD_u: 0              # not in Table IX-2: taken as zero
      Cm_M: 0.27           # per unit Mach
      # no thrust derivative in Table IX-2: CTx_u omitted (thrust independent of speed)
      CL_de: 0.338
      Cm_de: -1.34
      CY_beta: -0.96
      Cl_beta: -0.221
      Cn_beta: 0.150
      CY_p: 0              # not in Table IX-2: taken as zero
      Cl_p: -0.45
      Cn_p: -0.121
      CY_r: 0              # not in Table IX-2: taken as zero
      Cl_r: 0.101
      Cn_r: -0.30
      Cl_da: 0.0461
      Cn_da: 0.0064
      CY_dr: 0.175
      Cl_dr: 0.007
      Cn_dr: -0.109
