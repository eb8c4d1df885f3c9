# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Calspan NT-33A, flight condition 1 (power approach), with a pitch-rate command fly-by-wire
# system: an embedded example of the `command` block (README "The pilot's command path").
#
# The airframe is nt-33a.yaml's FC1, numbers unchanged: Heffley & Jewell, "Aircraft Handling
# Qualities Data", NASA CR-2144 (STI TR-1004-1), December 1972, Section II (NTRS 19730003312),
# Tables II-2, II-3 and II-7; transcription celikgo/galata tests/validation/reference/nt33a_fc1.csv
# @ efba587b. See nt-33a.yaml for the per-number locations.
#
# The command system is a design, not the NT-33A's own (its variable-stability system is not
# documented in CR-2144). Its structure is the issue's: pitch-rate command, q and n_z feedback,
# proportional-plus-integral forward compensation, a prefilter, a second-order actuator and a
# 0.08 s transport delay. Each value below is derived from the cited airframe or is a stated
# design choice:
#
#   surface command delta = sign * A(s) e^(-0.08 s) PI(s) [K_c P(s) F - K_q q - K_nz n_z]
#   (pilot sense; sign = -1 for the elevator, Cm_de < 0: workbench.dynamics.command_path)
#
# - PI(s) = (s + k_i)/s with k_i = 1/T_theta2 = 0.890 1/s: the airframe's theta/elevator zero
#   (computed from the Table II-3 derivatives: `workbench tf nt-33a` gives 1/T_theta2 = 0.8903
#   1/s), a design choice that puts the integral action where the airframe's path angle lags
#   its attitude.
# - A(s) = 75^2/(s^2 + 2*0.60*75 s + 75^2): a design choice, 25 times the target short-period
#   frequency (its equivalent delay 2 zeta/omega = 0.016 s).
# - K_q = 0.630 rad/(rad/s), K_nz = 0.1256 rad/g: chosen (numerically, delay left out) so that
#   the closed loop's short-period pair is at omega_n 3.00 rad/s, zeta 0.70 (roots -2.100 +-
#   2.142j). The other closed-loop roots (delay left out): a slow pair of real roots at -0.618
#   and -0.051 1/s, one at the origin (the PI integrator of q is the attitude), -0.890 (the
#   prefilter's pole) and the actuator pair at -43.6 +- 56.4j.
# - P(s) = (0.890/0.618) (s + 0.618)/(s + 0.890), the prefilter: its zero cancels the slow
#   closed-loop root at -0.618 and its pole the PI zero, so that q/F keeps the classical form
#   K (s + 1/T_theta2)/(s^2 + 2 zeta omega s + omega^2) (a design choice; unit gain at s = 0).
#   Coefficients as written below: num [1.439, 0.890], den [1, 0.890].
# - K_c = (K_q g/V + K_nz)/(F_s/n) = (0.630 * 32.174/228 + 0.1256)/10 = 0.02145 rad/lbf: in a
#   steady pull-up the integrator nulls the error, K_c F = K_q q + K_nz n_z with n_z = V q/g,
#   so the stick force per g is the design choice F_s/n = 10 lbf/g (MIL-F-8785C Table V, centre
#   stick, Level 1: at most 28.0 lb/g; at least 3.0 lb/g or 21/(n_L - 1)).
# - delay 0.08 s: the transport delay the issue asks for. With the actuator it gives the
#   equivalent time delay the LOES fit finds (0.114 s: Level 2 of MIL-F-8785C Table XIV), a
#   result of this design, not a target.
# - The pilot station is not given (geometry.pilot_x): CR-2144 Section II gives none.
#
# The modes and findings of this file are the command path's closed loop (delay as a Pade of
# order 4 for the roots; exact in every frequency response); the report shows the bare
# airframe beside it.
id: nt-33a-fbw
name: Calspan NT-33A with a pitch-rate command fly-by-wire system (design example)
class: IV            # MIL-F-8785C 1.3: trainer for Class IV (T-33 derivative)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-2144 (Heffley & Jewell, 1972), Section II, Tables II-2, II-3, II-7 (airframe); command system designed from them (file header)
notes: >-
  The airframe of nt-33a FC1, unchanged. The pitch command system is a documented design
  example, not the NT-33A's variable-stability system: every gain and filter is derived in the
  file header from the cited airframe or is a stated design choice.
geometry: {S: 234.8 ft^2, b: 37.54 ft, cbar: 6.72 ft}       # Table II-2 header, p.22
command:
  pitch:
    inceptor: force
    gain: {value: 0.02145 rad/lbf, estimated: "design choice: F_s/n = 10 lbf/g; K_c = (K_q g/V + K_nz)/(F_s/n)"}
    prefilter:
      compensator: {num: [1.439, 0.890], den: [1.0, 0.890]}   # design choice: (0.890/0.618)(s + 0.618)/(s + 0.890)
    feedback:
      - signal: q
        gain: {value: 0.630 rad/(rad/s), estimated: "design choice: closed-loop short period 3.00 rad/s, zeta 0.70 (delay left out)"}
      - signal: nz
        gain: {value: 0.1256 rad/g_load, estimated: "design choice: closed-loop short period 3.00 rad/s, zeta 0.70 (delay left out)"}
    forward: {proportional_integral: {value: 0.890 1/s, estimated: "design choice: k_i = 1/T_theta2 of the airframe (0.8903 1/s, computed from Table II-3)"}}
    actuator:
      wn: {value: 75 rad/s, estimated: "design choice: 25 x the target short-period frequency"}
      zeta: {value: 0.60, estimated: "design choice"}
    delay: {value: 0.08 s, estimated: "the transport delay of the design (issue 16)"}
    surface: elevator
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
    inertia: {axes: body, Ixx: 12700 slug*ft^2, Iyy: 20700 slug*ft^2, Izz: 32001 slug*ft^2, Ixz: 480 slug*ft^2}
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
