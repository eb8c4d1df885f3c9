# yaml-language-server: $schema=../schemas/aircraft.schema.json
# A documented yaw-damper example: the Etkin & Reid Boeing 747 at 40,000 ft, M 0.8 (the
# airframe of boeing-747-etkin-reid.yaml, numbers unchanged; see that file for the sources and
# the derivative conversion) with a yaw-rate-to-rudder loop closed around it.
#
# Bare, the Dutch roll (wn 0.947 rad/s, zeta 0.035, zeta*wn 0.033 1/s) is Level 3 against
# MIL-F-8785C 3.3.1.1 (Class III, Category B: Level 1 needs zeta >= 0.08, zeta*wn >= 0.15 1/s,
# wn >= 0.4 rad/s). The yaw damper is the classical one (Roskam Part II 11.2; Etkin & Reid
# ch. 8 design a 747 yaw damper of this form): body-axis yaw-rate gyro, a washout so that it
# does not oppose steady turns, a rudder servo. The loop values are representative choices,
# not Boeing's: washout 3 s, servo 10 1/s, gain 1.5 rad of rudder per rad/s of yaw rate
# (positive: r > 0 moves the rudder trailing edge left, Cn_dr < 0, yawing the nose back; the
# textbook's K_r = -1.5 in its negative-feedback drawing). `workbench gain` on this file gives
# Level 1 for gains 0.865 to 3.89 rad/(rad/s); 1.5 sits inside with a phase margin of 80 deg
# and an infinite gain margin (the washout leaves no phase crossover).
#
# Boeing 747 at 40,000 ft, M 0.8 (the same flight condition as NASA CR-2144 Section IX FC9),
# from Etkin & Reid, "Dynamics of Flight: Stability and Control", 3rd ed. (Wiley, 1996),
# the 747 example data (stability axes, SI). Copyrighted textbook: the numbers (facts) only.
# Transcription: a public one (Sam Weinberg, "Boeing 747 Flight Controller Model", MATLAB, "as
# referenced from Etkin's Dynamics of Flight"; repository not identified), as collected in
# /work/shared/reference/aircraft-data.md section 3.2a.
#
# Etkin & Reid write the force derivatives as C_x, C_z (stability axes, x forward, z down),
# not C_L, C_D. Their dimensional forms (theta0 = 0) are X_u = 0.5 rho u0 S C_xu,
# Z_u = -rho u0 S C_w0 + 0.5 rho u0 S C_zu, X_w = 0.5 rho u0 S C_xalpha,
# Z_w = 0.5 rho u0 S C_zalpha, Z_q = 0.25 rho u0 cbar S C_zq, Z_wdot = 0.25 rho cbar S C_zalphadot,
# M_u = 0.5 rho u0 cbar S C_mu. The mapping to this file's C_L/C_D form, which reproduces those
# dimensional derivatives in the workbench's equations, is:
#   CL = C_w0 = W/(qbar S)              (computed below; E&R give W, not C_L)
#   CD = C_D0 = 0.043                   (E&R: drag coefficient of the condition)
#   CL_alpha = -C_zalpha - CD           (C_zalpha = -(C_Lalpha + C_D))
#   CD_alpha = CL - C_xalpha            (C_xalpha = C_L - C_Dalpha)
#   CL_q = -C_zq, CL_alphadot = -C_zalphadot, CL_u = -C_zu
#   CD_u = 0 and CTx_u = C_xu           (E&R's C_xu = C_Tu - C_Du lumps thrust and drag; with
#                                        CD_u = 0 the loader's X_u = qS (CTx_u - CD_u)/(m V)
#                                        equals E&R's X_u/m = 0.5 rho u0 S C_xu / m)
#   Cm_*  as printed
#   CD_de = -C_xde, CL_de = -C_zde
id: boeing-747-yaw-damper
name: Boeing 747 with a yaw damper (Etkin & Reid example, 40,000 ft, M 0.8)
class: III           # MIL-F-8785C 1.3: large, heavy, low-to-medium-manoeuvrability airplane
basis: [MIL-F-8785C, MIL-STD-1797A, "14 CFR 25", CS-25]
source: Etkin & Reid, Dynamics of Flight, 3rd ed. (1996), Boeing 747 example data (numbers via a public transcription)
notes: >-
  Same condition as boeing-747-100 FC9 (CR-2144). Etkin & Reid's C_x/C_z derivatives are converted
  to the C_L/C_D form as documented in the file header. Etkin & Reid's aileron sign convention is
  opposite to CR-2144's (their C_lda is negative): aileron derivatives are kept as printed.
sas:
  - &yaw_damper      # the digital condition below samples this same loop (a YAML merge key)
    name: yaw damper
    input: r               # body-axis yaw rate
    surface: rudder
    gain: 1.5              # rad/(rad/s): rudder per yaw rate (positive = the damping sign here)
    washout: 3 s
    actuator: 10 1/s
    autopilot_mode: yaw_damper   # annunciator YD (Roskam Appendix E; workbench/data/autopilot_modes.yaml)
geometry: {S: 511 m^2, b: 59.64 m, cbar: 8.324 m}      # E&R 747 data, via the transcription
conditions:
  - id: cruise-40kft
    description: 40,000 ft, M 0.8, u0 235.9 m/s, W 2.83176e6 N (= CR-2144 FC9)
    source: Etkin & Reid 3rd ed., 747 example (via aircraft-data.md 3.2a)
    phase: CR            # high-altitude cruise
    altitude: 40000 ft
    speed: 235.9 m/s     # u0 as printed
    mach: 0.8
    qbar: 8472.5 Pa      # computed: 0.5 * rho * u0^2 with rho = 0.3045 kg/m^3 as printed
    weight: 2.83176e6 N
    # E&R give stability-axis inertias (Ixz negative; = CR-2144 FC9 body Ixz rotated by 4.6 deg)
    inertia: {axes: stability, Ixx: 0.247e8 kg*m^2, Iyy: 0.449e8 kg*m^2, Izz: 0.673e8 kg*m^2, Ixz: -0.212e7 kg*m^2}
    # E&R's stability axes need no trim alpha for the dynamics (theta0 = 0 as printed); the
    # body-axis value is taken from CR-2144 FC9 for the body bank angle only.
    trim: {alpha: {value: 4.6 deg, estimated: "CR-2144 FC9 body-axis trim alpha"}, gamma: 0 deg}
    aero: &cruise_aero   # the digital condition below reads the same derivatives (a YAML alias)
      CL: 0.6541           # computed: W/(qbar S) = 2.83176e6 / (8472.5 * 511) (E&R C_w0)
      CD: 0.043            # C_D0 as printed
      CL_alpha: 4.877      # -C_zalpha - CD = 4.9200 - 0.043
      CD_alpha: 0.4348     # CL - C_xalpha = 0.6541 - 0.2193
      Cm_alpha: -1.0230
      CL_alphadot: -5.8960 # -C_zalphadot (C_zalphadot = +5.8960: agrees with CR-2144's negative C_Lalphadot)
      Cm_alphadot: -6.3140
      CL_q: 5.9210         # -C_zq (C_zq = -5.9210)
      Cm_q: -23.9200
      CL_u: 0.1060         # -C_zu (C_zu = -0.1060)
      CD_u: 0              # drag-speed effect is inside C_xu (see CTx_u)
      Cm_u: 0.1043
      CTx_u: -0.1080       # = C_xu as printed (E&R's C_xu = C_Tu - C_Du); see the header
      CL_de: 0.3648        # -C_zde (C_zde = -0.3648)
      CD_de: 3.818e-6      # -C_xde (C_xde = -3.818e-6)
      Cm_de: -1.444
      # lateral, as printed (stability axes); E&R give no C_yp, C_yr
      CY_beta: -0.8771
      Cl_beta: -0.2797
      Cn_beta: 0.1946
      CY_p: 0              # not given by E&R: taken as zero
      Cl_p: -0.3295
      Cn_p: -0.04073
      CY_r: 0              # not given by E&R: taken as zero
      Cl_r: 0.3040
      Cn_r: -0.2737
      # E&R's aileron convention: their C_lda is negative (opposite sign to CR-2144 FC9's
      # L'_da = +0.143); kept as printed
      Cl_da: -1.368e-2
      Cn_da: -1.973e-4
      CY_dr: 0.1146
      Cl_dr: 6.976e-3
      Cn_dr: -0.1257

  # The same airplane and point with the yaw damper implemented digitally: the gyro signal
  # (through the same washout) sampled every 0.5 s and the rudder command held between
  # samples (zero-order hold). 2 Hz is a deliberately slow rate, chosen so that the effect of
  # sampling shows in the report (Roskam Part II ch. 12: "for high sampling rates digital
  # systems behave almost like analog systems"); like the loop values above it is a
  # representative choice, not Boeing's. The report shows the sampled step response beside the
  # continuous one, the w' Bode plot and the sample periods at which the Dutch roll damping
  # halves and the loop goes unstable.
  - id: cruise-40kft-digital
    description: as cruise-40kft, the yaw damper sampled every 0.5 s (ZOH)
    source: Etkin & Reid 3rd ed., 747 example (via aircraft-data.md 3.2a); loop values representative
    phase: CR
    altitude: 40000 ft
    speed: 235.9 m/s
    mach: 0.8
    qbar: 8472.5 Pa
    weight: 2.83176e6 N
    inertia: {axes: stability, Ixx: 0.247e8 kg*m^2, Iyy: 0.449e8 kg*m^2, Izz: 0.673e8 kg*m^2, Ixz: -0.212e7 kg*m^2}
    trim: {alpha: {value: 4.6 deg, estimated: "CR-2144 FC9 body-axis trim alpha"}, gamma: 0 deg}
    aero: *cruise_aero
    sas:
      - <<: *yaw_damper  # the loop of the aircraft's sas block, as cruise-40kft
        sample_period: 0.5 s
