# The autopilot modes an aircraft file may name in a loop's `autopilot_mode:` key, and the
# engage logic between them (workbench/aircraft/autopilot.py loads and validates this file hard).
#
# The function catalogue is Roskam, Airplane Flight Dynamics and Automatic Flight Controls,
# Part II (1998), §11.4 p. 801; the annunciators are Appendix E's Century 2000 list (AP, ATT,
# ALT, GS, YD, HDG, NAV, APR, REV, FD, ...). Appendix E and §11.4 give the principle of the
# engage logic, "the autopilot must be designed so that conflicting modes cannot be selected
# by the pilot"; which modes conflict the book does not tabulate, so every rule below beyond
# that sentence is marked `basis: engineering_practice`, with its reason.
#
# mode keys:
#   name        what the mode is called
#   axis        longitudinal or lateral (the axis of its loops)
#   function    the row of Roskam §11.4's catalogue it belongs to
#   signals     the loop inputs its loops may sense: the outer loop's and the inner loops' of
#               the book's block diagrams and their remedies (an untagged inner loop of a
#               cascade belongs to its outer loop's mode and is checked against this list too)
#   surfaces    what its loops may drive
#   annunciator what the mode panel shows; `annunciator_basis: book` when Appendix E lists it
#   source      where the book treats the mode
version: 1
principle:
  text: "the autopilot must be designed so that conflicting modes cannot be selected by the pilot"
  source: "Roskam Part II §11.4 p. 801; Appendix E (mode logic: prevent selection of conflicting modes)"
modes:
  pitch_attitude_hold:
    name: pitch attitude hold
    axis: longitudinal
    function: longitudinal control/hold
    signals: [theta, q]
    surfaces: [elevator]
    annunciator: AP
    annunciator_basis: engineering_practice  # Appendix E lists AP = Autopilot; that the basic engaged autopilot holds attitude is practice
    source: "Roskam Part II §11.5.1, Figs 11.22-11.31 (vertical gyro, inner pitch-rate loop of Fig 11.29)"
  altitude_hold:
    name: altitude hold
    axis: longitudinal
    function: longitudinal control/hold
    signals: [h, hdot, gamma, theta, q, nz]
    surfaces: [elevator]
    annunciator: ALT
    annunciator_basis: book
    source: "Roskam Part II §11.5.2, Figs 11.37-11.38 (remedies: pitch-attitude or vertical-acceleration feedback, lead-lag)"
  vertical_speed_hold:
    name: climb or descent rate hold
    axis: longitudinal
    function: longitudinal control/hold
    signals: [hdot, gamma, theta, q, nz]
    surfaces: [elevator]
    annunciator: VS
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801 (climb or descent rate)"
  airspeed_hold:
    name: airspeed hold through the elevator
    axis: longitudinal
    function: longitudinal control/hold
    signals: [u, theta, q]
    surfaces: [elevator]
    annunciator: IAS
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801 (airspeed or Mach number), §11.5.3"
  mach_hold:
    name: Mach hold through the elevator
    axis: longitudinal
    function: longitudinal control/hold
    signals: [mach, u, theta, q]
    surfaces: [elevator]
    annunciator: MACH
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.5.3.3, Figs 11.46-11.48"
  glideslope_hold:
    name: glideslope intercept and hold
    axis: longitudinal
    function: longitudinal navigation
    signals: [glideslope_deviation, glideslope_error, h, hdot, gamma, theta, q, nz]
    surfaces: [elevator]
    annunciator: GS
    annunciator_basis: book
    source: "Roskam Part II §11.7.1-11.7.2, Figs 11.78-11.81"
  flare:
    name: automatic flare
    axis: longitudinal
    function: longitudinal navigation
    signals: [h, hdot, gamma, theta, q, nz]
    surfaces: [elevator]
    annunciator: FLARE
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.7.3, eqns 11.33-11.45, Figs 11.82-11.85"
  control_stick_steering:
    name: control wheel / control stick steering
    axis: longitudinal
    function: longitudinal control/hold
    signals: [q, theta, nz]
    surfaces: [elevator]
    annunciator: CWS
    annunciator_basis: book  # Appendix E: the CWS/CSS engage switch
    source: "Roskam Part II §11.5.4, Figs 11.54-11.59 (pitch-rate command, rate-gyro inner loop); Appendix E"
  pitch_damper:
    name: pitch damper (pitch stability augmentation)
    axis: longitudinal
    function: stability augmentation
    signals: [q, alpha, nz]
    surfaces: [elevator]
    annunciator: null
    annunciator_basis: engineering_practice  # a damper has no mode-panel annunciator in Appendix E's list
    source: "Roskam Part II §11.2 Fig 11.11 (pitch damper), §11.3.1-11.3.2 (angle-of-attack and load-factor feedback)"
  yaw_damper:
    name: yaw damper
    axis: lateral
    function: stability augmentation
    signals: [r, beta]
    surfaces: [rudder]
    annunciator: YD
    annunciator_basis: book
    source: "Roskam Part II §11.2 (yaw damper), §11.3.3 Fig 11.18 (sideslip-to-rudder); Appendix E (tilted rate gyros)"
  roll_damper:
    name: roll damper
    axis: lateral
    function: stability augmentation
    signals: [p]
    surfaces: [aileron]
    annunciator: null
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.2 (roll damper)"
  bank_angle_hold:
    name: bank angle hold
    axis: lateral
    function: lateral-directional control/hold
    signals: [phi, p]
    surfaces: [aileron]
    annunciator: ROL
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.6 p. 833 (bank angle hold mode)"
  heading_hold:
    name: heading angle hold
    axis: lateral
    function: lateral-directional control/hold
    signals: [psi, phi, p, r]
    surfaces: [aileron]
    annunciator: HDG
    annunciator_basis: book
    source: "Roskam Part II §11.6 pp. 833, 836 (heading angle hold mode, bank-angle inner loop)"
  turn_rate_hold:
    name: turn rate hold at constant altitude and speed
    axis: lateral
    function: lateral-directional control/hold
    signals: [r, phi, p]
    surfaces: [aileron]
    annunciator: TRN
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801; Appendix E (tilted rate gyros in turn rate systems)"
  localizer_hold:
    name: localizer intercept and hold
    axis: lateral
    function: lateral-directional navigation
    signals: [localizer_deviation, localizer_error, psi, phi, p, r]
    surfaces: [aileron]
    annunciator: NAV/APR
    annunciator_basis: book  # Appendix E: NAV = Navigation, APR = Approach
    source: "Roskam Part II §11.8, eqns 11.46-11.47 (a heading-command system keeps the c.g. on the beam)"
  autothrottle:
    name: autothrottle (speed or Mach through the throttle)
    axis: longitudinal
    function: longitudinal control/hold
    signals: [u, mach]
    surfaces: [throttle]
    annunciator: A/THR
    annunciator_basis: engineering_practice
    source: "Roskam Part II §11.5.3, Fig 11.39 (autothrottle)"
# Two different modes of one group engaged together at a condition conflict. The rules are
# checked in this order; a pair is refused by the first rule that holds both.
conflicts:
  - id: vertical_path
    rule: one vertical-path mode at a time
    modes: [altitude_hold, vertical_speed_hold, glideslope_hold, flare, airspeed_hold, mach_hold]
    reason: >-
      each mode holds its own vertical path (altitude, climb rate, the beam, the flare law) or
      holds speed by the path, all through the elevator; one surface holds one output in a steady
      state, so two such modes command contradicting attitudes
    basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801 and Appendix E (the principle); the grouping is engineering practice"
  - id: pitch_command
    rule: one source of the pitch-attitude command
    modes: [pitch_attitude_hold, control_stick_steering, altitude_hold, vertical_speed_hold, glideslope_hold, flare, airspeed_hold, mach_hold]
    reason: >-
      the attitude reference is set by the pilot through control stick steering, by attitude hold,
      or by a vertical-path or speed mode as its outer loop, never by two at once (a path mode's
      attitude loop is its inner loop: leave that loop's autopilot_mode out)
    basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801 and Appendix E (the principle); §11.5.4 (CSS holds attitude on release)"
  - id: lateral_path
    rule: one lateral-path mode at a time
    modes: [bank_angle_hold, heading_hold, turn_rate_hold, localizer_hold]
    reason: >-
      each mode sets the bank-angle command through the ailerons (bank, heading, turn rate, the
      localizer beam through a heading command); two at once command contradicting bank angles
    basis: engineering_practice
    source: "Roskam Part II §11.4 p. 801 and Appendix E (the principle); §11.8 (the localizer commands the heading)"
  - id: speed
    rule: speed held by one controller
    modes: [autothrottle, airspeed_hold, mach_hold]
    reason: >-
      the autothrottle holds speed through the throttle and airspeed or Mach hold through the
      elevator; both at once act on one output towards two references by two paths, so they fight
    basis: engineering_practice
    source: "Roskam Part II §11.5.3 (speed through the autothrottle or through the elevator); the exclusion is engineering practice"
