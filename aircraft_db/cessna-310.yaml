# yaml-language-server: $schema=../schemas/aircraft.schema.json
# Cessna 310, a light twin: Roskam, "Airplane Flight Dynamics and Automatic Flight Controls",
# Part I, Appendix B (pp. 487-489), as transcribed independently by
#   U: FGDATA/fgdata Aircraft-uiuc/Cessna310/aircraft.dat and models/cessna310/linear.html
#      @ 0508a7a0b3b328aeddf1f11d0cdeb0cac19b5e7e (aileron signs reversed there: "sign reversed");
#   P: AeroPython/PyFME src/pyfme/aircrafts/cessna_310.py @ 20e564ec (Napolitano p. 589);
#   J: JSBSim-Team/jsbsim aircraft/c310/c310.xml, J1 @ 0282c11a (Roskam cruise values).
# Approach set: CamiloJSO/flightdynamics-cessna310 Cessna310_approach_aircraft.m @ 9c81f1bc
# (single source; three longitudinal values confirmed by J's alpha schedules).
# All via shared/reference/aircraft-data-2.md section 3, Roskam sign convention (C_lda > 0,
# C_nda < 0, C_ndr < 0). Engine positions, rudder and aileron travel: JSBSim c310.xml (the
# files say their locations are estimates from external 3-views); rudder travel +-27 deg from
# J2's description citing NASA TN D-4983 (Fink & Freeman 1969).
# Published minimum control speed: 81 KIAS (Cessna Model 310 1975 Owner's Manual, Fig. 3-1);
# a plausibility check only (aircraft-data-2.md 3.3: expect agreement within about 15 %).
id: cessna-310
name: Cessna 310 (Roskam data)
class: I             # MIL-F-8785C 1.3: small, light airplane (a light twin)
basis: [MIL-F-8785C, "14 CFR 23", CS-23]
source: Roskam Part I App. B pp. 487-489 via UIUC, PyFME and JSBSim transcriptions (aircraft-data-2.md section 3)
part23_category: normal
notes: >-
  No speed derivatives are given (CL_u, CD_u, Cm_u written as 0), so the phugoid is not
  comparable with flight data. I_yy = 1939 slug ft^2 is printed identically by every copy but
  looks low for a 4,600 lb twin. Thrust is eta*P/V with eta = 0.8 (an estimate, as in
  aircraft-data-2.md 3.3); windmilling drag is neglected (feathering propellers).
geometry: {S: 175.0 ft^2, b: 36.9 ft, cbar: 4.79 ft}      # U, P
controls:
  controller: wheel
  aileron: {max: {value: 16 deg, estimated: "mean of 14 deg up / 18 deg down (JSBSim c310.xml FCS)"}}
  rudder: {max: {value: 27 deg, published: "JSBSim c310.xml description citing NASA TN D-4983"}}
  elevator: {max_up: 16.5 deg, max_down: 15 deg}          # JSBSim c310 J1
engines:
  - {id: left, y: {value: -5.83 ft, estimated: "JSBSim c310.xml thrust-line y = -70 in (an estimate in that file)"}, power: {value: 285 hp, published: "Continental IO-520-MB, 285 BHP (Cessna 310R)"}, propeller_efficiency: {value: 0.8, estimated: "typical constant-speed propeller at low speed"}}
  - {id: right, y: {value: 5.83 ft, estimated: "JSBSim c310.xml thrust-line y = +70 in"}, power: {value: 285 hp, published: "Continental IO-520-MB, 285 BHP"}, propeller_efficiency: {value: 0.8, estimated: "typical constant-speed propeller at low speed"}}
engine_out: {drag_yaw_factor: 0.0}     # feathered propeller: windmilling drag neglected (estimate)
conditions:
  - id: cruise
    description: 8,000 ft, 185 kt TAS (M 0.288), W 4,600 lb, c.g. 0.33 cbar, alpha 0
    source: U linear.html (condition), U/P/J (derivatives)
    phase: CR
    altitude: 8000 ft
    speed: 185 kt
    qbar: 91.2 lbf/ft^2
    weight: 4600 lbf
    inertia: &c310_inertia {axes: body, Ixx: 8884 slug*ft^2, Iyy: 1939 slug*ft^2, Izz: 11001 slug*ft^2, Ixz: 0 slug*ft^2}
    trim: {alpha: 0 deg, gamma: 0 deg}
    aero:
      CL: {value: 0.288, published: "C_L0 at alpha 0 (= W/(qbar S) = 0.2882)"}
      CD: 0.029          # C_D0 at alpha 0
      CL_alpha: 4.58
      CD_alpha: 0.16
      Cm_alpha: -0.137
      CL_alphadot: 5.3
      Cm_alphadot: -12.7
      CL_q: 9.7
      Cm_q: -26.3
      CL_u: 0            # not in the transcriptions
      CD_u: 0
      Cm_u: 0
      CL_de: 0.81
      Cm_de: -2.26
      CY_beta: -0.698
      Cl_beta: -0.1096
      Cn_beta: 0.1444
      CY_p: -0.141
      Cl_p: -0.551
      Cn_p: -0.0257
      CY_r: 0.355
      Cl_r: 0.0729
      Cn_r: -0.1495
      CY_da: 0
      Cl_da: 0.172
      Cn_da: -0.0168
      CY_dr: 0.230
      Cl_dr: 0.0192
      Cn_dr: -0.1152
  - id: approach
    description: sea level, 82 kt, W 4,600 lb, alpha about 6.6 deg (flaps down)
    source: CamiloJSO Cessna310_approach_aircraft.m (single source) via aircraft-data-2.md 3.2
    phase: PA
    altitude: 0 ft
    speed: 82 kt
    weight: 4600 lbf
    inertia: *c310_inertia
    trim: {alpha: {value: 6.6 deg, estimated: "from JSBSim's alpha schedule of CL_de, CL_alphadot, CL_q (aircraft-data-2.md 3.2)"}, gamma: 0 deg}
    aero:
      CL: {value: 1.155, estimated: "W/(qbar S) at ISA sea level (C_L0 + C_La alpha gives 1.168)"}
      CD: {value: 0.170, estimated: "C_D0 0.0811 + (C_L - C_Lmin,drag)^2/(pi e A), e 0.73, C_Lmin,drag -0.1032"}
      CL_alpha: 4.58
      CD_alpha: {value: 0.646, estimated: "2 (C_L - C_Lmin,drag) C_La/(pi e A) of the same polar"}
      Cm_alpha: -0.619
      CL_alphadot: 4.1
      Cm_alphadot: -11.4
      CL_q: 8.4
      Cm_q: -25.1
      CL_u: 0
      CD_u: 0
      Cm_u: 0
      CL_de: 0.77
      Cm_de: -2.16
      CY_beta: -0.577
      Cl_beta: -0.0965
      Cn_beta: 0.1683
      CY_p: -0.2897
      Cl_p: -0.566
      Cn_p: -0.1021
      CY_r: 0.355
      Cl_r: 0.2433
      Cn_r: -0.1947
      CY_da: 0
      Cl_da: 0.172       # printed -0.1720 (UIUC-style sign), Roskam sign +
      Cn_da: -0.0676     # printed +0.0676, Roskam sign -
      CY_dr: 0.230
      Cl_dr: 0.0192
      Cn_dr: -0.1152
