# yaml-language-server: $schema=../../schemas/aircraft.schema.json
# INVENTED EXAMPLE (not published data, not verified; kept out of the embedded database, so
# `workbench list` and the audits do not offer it): a statically unstable fighter for the
# control-stick-steering example of Roskam Part II 11.5.4 (Figs 11.56-11.59; seed-methods VC-27).
# The book's airplane (Part I Table 5.5, a canard fighter) and its pitch-rate-to-canard transfer
# function are not in the pages at hand, so this file builds a stand-in: the Douglas A-4D
# Skyhawk, flight condition 1 (sea level, M 0.4, cruise) of a-4d.yaml -- Teper, "Aircraft
# Stability and Control Data", NASA CR-96008 (STI TR-176-1), April 1969, Section III, Tables
# III-A to III-C (NTRS 19690022405); transcription celikgo/galata tests/validation/reference/
# a4d_fc1.csv @ 59d750623596bd17eeee2b70735972ed3c921bf3 -- with the c.g. moved 1.5 ft (0.139
# cbar) aft until the airframe is statically unstable (M_w > 0, i.e. C_m_alpha > 0).
# Moving the c.g. aft by dx along the body x axis adds -dx * Z (Z the body-axis normal force) to
# the pitching moment, so M_w, M_u and M_de (per Iyy) gain -dx * Z_w, Z_u, Z_de * m/Iyy
# (m = 17,578/32.174 slug, Iyy = 25,900 slug ft^2); Z_q = Z_wdot = 0 here, so M_q and M_wdot
# are unchanged; the shift of Iyy (m dx^2, 4.7 %) is neglected. Those three values are marked
# estimated (INVENTED) below; every other number is a-4d.yaml's.
#
# Control stick steering (Roskam Fig 11.56, structure only): a rate gyro (K_rg) feeds an
# integrating servo K_s/s (K_s = 1 1/s, chosen) driving the elevator through a 40 rad/s servo
# (the book's canard servo break frequency): delta_e = K_s K_rg (q_cmd - q)/s * 40/(s + 40).
# With the pilot's hands off (q_cmd = 0) the servo's integral of q is K_s K_rg theta: the loop
# is written on theta (gain K_s K_rg rad/rad), the same loop transfer function without the
# servo integrator's root at s = 0 that q/delta_e's zero at the origin would cancel (the
# attitude the loop holds after release; tests/test_stick_steering.py composes the q form).
# K_rg = 0.5 and 1.0 deg/deg/s are the book's (Figs 11.57, 11.58); with the A-4D's elevator
# (M_de < 0) the stabilising sign is gain > 0. The book's GM 19 dB and PM 45 deg are for its
# own airplane and are NOT reproduced here (tests/test_stick_steering.py).
id: a-4d-aft-cg-stick-steering
name: Douglas A-4D, c.g. moved aft (invented), control stick steering
class: IV            # MIL-F-8785C 1.3: high-manoeuvrability airplane (attack)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: INVENTED from NASA CR-96008 (Teper, 1969) A-4D FC1 with the c.g. moved 1.5 ft aft; loop structure after Roskam Part II Fig 11.56
notes: >-
  Invented, unverified example: the A-4D's FC1 data with the c.g. 1.5 ft aft, which makes the
  airframe statically unstable (M_w > 0); M_w, M_u and M_de are computed here, not published.
  It stands in for Roskam's unstable canard fighter, whose data are not available: the book's
  gain and phase margins (19 dB, 45 deg) are not claimed for it.
geometry: {S: 260 ft^2, b: 27.5 ft, cbar: 10.8 ft}
conditions:
  - id: aft-cg-krg-0.5
    description: sea level, M 0.4, cruise, c.g. 1.5 ft aft (invented, unstable); stick steering K_rg 0.5 deg/deg/s
    source: CR-96008 Tables III-A to III-C via galata a4d_fc1.csv @ 59d75062, c.g. moved 1.5 ft aft (INVENTED); loop after Roskam Pt II Fig 11.56
    phase: CR            # assigned (clean; CR-96008 names no phase)
    altitude: 0 ft
    speed: 447 ft/s
    mach: 0.4
    qbar: 237 lbf/ft^2
    weight: 17578 lbf
    inertia: {axes: body, Ixx: 8780 slug*ft^2, Iyy: 25900 slug*ft^2, Izz: 28500 slug*ft^2, Ixz: -4070 slug*ft^2}
    trim: {alpha: 4.7 deg, gamma: 0 deg}
    sas:
      - name: stick steering
        input: theta
        surface: elevator
        gain: 0.5          # K_s K_rg: rate gyro K_rg = 0.5 deg/deg/s (Roskam Fig 11.57), integrating servo K_s = 1 1/s
        actuator: 40 1/s     # servo break frequency 40 rad/s
    dimensional:
      axes: body
      primed: true
      # Table III-B (PDF p.49); X_q, Z_wdot, Z_q are not in the transcription: taken as zero
      X_u: -0.00934
      X_w: 0.0687
      X_q: 0
      X_de: 7.612
      Z_u: -0.0765
      Z_w: -0.899
      Z_wdot: 0
      Z_q: 0
      Z_de: -42.08
      M_u: {value: 0.004741, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_u - 1.5 ft * Z_u * m/Iyy (printed 0.00232)"}
      M_w: {value: 0.005646, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_w - 1.5 ft * Z_w * m/Iyy (printed -0.0228)"}
      M_wdot: -0.000763
      M_q: -1.151
      M_de: {value: -12.396529, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_de - 1.5 ft * Z_de * m/Iyy (printed -13.728)"}
      # Table III-C (PDF p.50); Y_p, Y_r are not tabulated: taken as zero
      Y_v: -0.2484
      Y_p: 0
      Y_r: 0
      # Y*_da, Y*_dr taken as per V in 1/s (Teper's starred form; the csv labels them "1/s2")
      Y_da: -0.00582 1/s
      Y_dr: 0.044 1/s
      L_beta: -29.71
      L_p: -1.813
      L_r: 0.8731
      L_da: 17.2
      L_dr: 8.217
      N_beta: 13.203
      N_p: -0.029
      N_r: -0.5761
      N_da: 1.4875
      N_dr: -0.1953
  - id: aft-cg-krg-1.0
    description: sea level, M 0.4, cruise, c.g. 1.5 ft aft (invented, unstable); stick steering K_rg 1.0 deg/deg/s
    source: CR-96008 Tables III-A to III-C via galata a4d_fc1.csv @ 59d75062, c.g. moved 1.5 ft aft (INVENTED); loop after Roskam Pt II Fig 11.56
    phase: CR            # assigned (clean; CR-96008 names no phase)
    altitude: 0 ft
    speed: 447 ft/s
    mach: 0.4
    qbar: 237 lbf/ft^2
    weight: 17578 lbf
    inertia: {axes: body, Ixx: 8780 slug*ft^2, Iyy: 25900 slug*ft^2, Izz: 28500 slug*ft^2, Ixz: -4070 slug*ft^2}
    trim: {alpha: 4.7 deg, gamma: 0 deg}
    sas:
      - name: stick steering
        input: theta
        surface: elevator
        gain: 1.0          # K_s K_rg: rate gyro K_rg = 1.0 deg/deg/s (Roskam Fig 11.58), integrating servo K_s = 1 1/s
        actuator: 40 1/s     # servo break frequency 40 rad/s
    dimensional:
      axes: body
      primed: true
      # Table III-B (PDF p.49); X_q, Z_wdot, Z_q are not in the transcription: taken as zero
      X_u: -0.00934
      X_w: 0.0687
      X_q: 0
      X_de: 7.612
      Z_u: -0.0765
      Z_w: -0.899
      Z_wdot: 0
      Z_q: 0
      Z_de: -42.08
      M_u: {value: 0.004741, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_u - 1.5 ft * Z_u * m/Iyy (printed 0.00232)"}
      M_w: {value: 0.005646, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_w - 1.5 ft * Z_w * m/Iyy (printed -0.0228)"}
      M_wdot: -0.000763
      M_q: -1.151
      M_de: {value: -12.396529, estimated: "INVENTED: c.g. 1.5 ft aft of CR-96008 FC1; M_de - 1.5 ft * Z_de * m/Iyy (printed -13.728)"}
      # Table III-C (PDF p.50); Y_p, Y_r are not tabulated: taken as zero
      Y_v: -0.2484
      Y_p: 0
      Y_r: 0
      # Y*_da, Y*_dr taken as per V in 1/s (Teper's starred form; the csv labels them "1/s2")
      Y_da: -0.00582 1/s
      Y_dr: 0.044 1/s
      L_beta: -29.71
      L_p: -1.813
      L_r: 0.8731
      L_da: 17.2
      L_dr: 8.217
      N_beta: 13.203
      N_p: -0.029
      N_r: -0.5761
      N_da: 1.4875
      N_dr: -0.1953
