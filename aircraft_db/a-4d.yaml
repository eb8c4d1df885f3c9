# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Douglas A-4D Skyhawk, flight condition 1 (sea level, M 0.4), clean flexible airplane.
# Every number: Teper, "Aircraft Stability and Control Data", NASA CR-96008 (STI TR-176-1),
# April 1969, Section III, Tables III-A to III-C (NTRS 19690022405).
# Transcription (numbers only): celikgo/galata tests/validation/reference/a4d_fc1.csv and
# models/a4d/PROVENANCE.md @ 59d750623596bd17eeee2b70735972ed3c921bf3 (aircraft-data.md 5).
# Teper gives the derivatives about body-fixed centreline axes, primed L', N' (Ixz eliminated).
# No published modal results were located for this condition (aircraft-data.md 5).
id: a-4d
name: Douglas A-4D Skyhawk
class: IV            # MIL-F-8785C 1.3: high-manoeuvrability airplane (attack)
basis: [MIL-F-8785C, MIL-STD-1797A]
source: NASA CR-96008 (Teper, 1969), Section III, Tables III-A to III-C
notes: >-
  Flight condition 1 of Teper's eight; phase CR assigned (clean, no gear/flaps-down
  configuration named). Rudder derivatives look odd (L'_dr 8.217 against N'_dr -0.1953) but are
  kept as transcribed; they do not affect the modes.
# Geometry from galata's PROVENANCE.md (Table III-A): S 260 ft^2, b 27.5 ft, cbar 10.8 ft
geometry: {S: 260 ft^2, b: 27.5 ft, cbar: 10.8 ft}
conditions:
  - id: FC1
    description: sea level, M 0.4, 447 ft/s, W 17,578 lb, clean
    source: CR-96008 Table III-A (PDF p.48), III-B (PDF p.49), III-C (PDF p.50), via galata a4d_fc1.csv @ 59d75062
    phase: CR            # assigned (clean; CR-96008 names no phase)
    altitude: 0 ft
    speed: 447 ft/s
    mach: 0.4
    qbar: 237 lbf/ft^2
    weight: 17578 lbf    # Table III-A header (m = 546 slug in PROVENANCE.md)
    inertia: {axes: body, Ixx: 8780 slug*ft^2, Iyy: 25900 slug*ft^2, Izz: 28500 slug*ft^2, Ixz: -4070 slug*ft^2}   # Table III-A header; Ixz negative as printed
    trim: {alpha: 4.7 deg, gamma: 0 deg}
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
      M_u: 0.00232
      M_w: -0.0228
      M_wdot: -0.000763
      M_q: -1.151
      M_de: -13.728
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
