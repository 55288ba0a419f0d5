# KUKA LWR IV+ for tauguard with the thesis zero pattern.
#
# Kinematics: Craig modified DH, thesis Table 2.4 (../shared/reference/thesis-data.yaml: lwr4.mdh).
# Inertia: the ISIR_CAD_mdh set of ../shared/reference/robots/lwr4.yaml (SolidWorks CAD values
#   of kuka-isir/rtt_lwr at commit 2498cb6c, moved into the MDH link frames; physically
#   consistent). COM in the link frame, inertia about the COM with link-frame axes.
# Limits: position, velocity and torque from the CentroEPiaggio kuka-lwr description as
#   transcribed in lwr4.yaml (they match the commonly quoted LWR4+ data sheet).
#   ACCELERATION LIMITS ARE ASSUMED: no public source gives them; 10 rad/s^2 is a design
#   bound for tauguard's range analysis, not a KUKA figure.
# Friction: thesis Table 2.2, the effective motor-side Coulomb friction B B_theta^-1 tau_fr
#   (C+ for positive, C- for negative velocity); the thesis found a Coulomb model sufficient
#   (Section 2.4.1), so viscous friction is 0. Rotor inertia is not published: 0.
# Zero pattern: thesis Table 2.5. Link 1 keeps only ZZ1; links 2..7 have XY = XZ = MX = 0,
# and no link has a rotor inertia parameter IA (Table 2.5 has none).
# The CAD values of the zeroed parameters that affect the torques are small (about the link
# origin |XY|, |XZ| <= 1.8e-7 kg m^2, |MX| <= 3.3e-6 kg m; tauguard-gen prints the largest)
# and are dropped from the model; with this pattern the LWR has the 25 base parameters of
# Table 2.6.
format: tauguard-robot-1
name: lwr4_zero_pattern
description: KUKA LWR IV+ (7 revolute joints), thesis Table 2.5 zero pattern
gravity: [0, 0, -9.81]
convention: modified_dh
joints:
  - name: A1
    dh: {alpha_deg: 0, a: 0, d: 0}
    limits: {position_deg: [-170, 170], velocity_deg_s: 110, acceleration_rad_s2: 10, torque: 176}
    friction: {coulomb_pos: 0.2508, coulomb_neg: -0.2591, viscous: 0}
    link:
      name: link1
      mass: 2.30339938771869
      com: [-6.33965e-08, 0.0233273473, -0.0903537096]
      inertia_com: {xx: 0.0156081164, yy: 0.0153467542, zz: 0.0044073608, xy: 5.9732e-08, xz: -1.64781e-07, yz: 0.00319168949}
  - name: A2
    dh: {alpha_deg: 90, a: 0, d: 0}
    limits: {position_deg: [-120, 120], velocity_deg_s: 110, acceleration_rad_s2: 10, torque: 176}
    friction: {coulomb_pos: 0.4902, coulomb_neg: -0.4939, viscous: 0}
    link:
      name: link2
      mass: 2.30343543179071
      com: [1.26775e-06, 0.0736556727, 0.0327464865]
      inertia_com: {xx: 0.0142348526, yy: 0.00424792209, zz: 0.0141319978, xy: 1.70704e-07, xz: 3.73763e-08, yz: -0.00228090337}
  - name: E1
    dh: {alpha_deg: -90, a: 0, d: 0.4}
    limits: {position_deg: [-170, 170], velocity_deg_s: 128, acceleration_rad_s2: 10, torque: 100}
    friction: {coulomb_pos: 0.3609, coulomb_neg: -0.3717, viscous: 0}
    link:
      name: link3
      mass: 2.30342143971329
      com: [-1.40921e-06, -0.0233297626, -0.0903495275]
      inertia_com: {xx: 0.0156098024, yy: 0.0153476851, zz: 0.00440714309, xy: 4.7548e-08, xz: 1.17852e-07, yz: -0.0031921587}
  - name: A3
    dh: {alpha_deg: -90, a: 0, d: 0}
    limits: {position_deg: [-120, 120], velocity_deg_s: 128, acceleration_rad_s2: 10, torque: 100}
    friction: {coulomb_pos: 0.3491, coulomb_neg: -0.3581, viscous: 0}
    link:
      name: link4
      mass: 2.30343586527606
      com: [1.12239e-07, -0.0736588157, 0.0327442387]
      inertia_com: {xx: 0.0142336553, yy: 0.00424816761, zz: 0.0141315529, xy: 1.56827e-07, xz: -5.89296e-08, yz: 0.00228056254}
  - name: A4
    dh: {alpha_deg: 90, a: 0, d: 0.39}
    limits: {position_deg: [-170, 170], velocity_deg_s: 204, acceleration_rad_s2: 10, torque: 100}
    friction: {coulomb_pos: 0.2945, coulomb_neg: -0.3034, viscous: 0}
    link:
      name: link5
      mass: 1.60059828363332
      com: [-6.00825e-07, 0.020775187, -0.112294605]
      inertia_com: {xx: 0.0088080662, yy: 0.00813520145, zz: 0.00359712268, xy: 1.2282e-07, xz: -5.66844e-08, yz: 0.00261443544}
  - name: A5
    dh: {alpha_deg: 90, a: 0, d: 0}
    limits: {position_deg: [-120, 120], velocity_deg_s: 184, acceleration_rad_s2: 10, torque: 38}
    friction: {coulomb_pos: 1.1474, coulomb_neg: -1.1174, viscous: 0}
    link:
      name: link6
      mass: 1.49302436988808
      com: [-2.64519e-08, -0.00295324742, 0.00451753627]
      inertia_com: {xx: 0.00298541138, yy: 0.00323627047, zz: 0.00299834928, xy: -1.71667e-09, xz: 3.97659e-09, yz: 2.53647351e-05}
  - name: A6
    dh: {alpha_deg: -90, a: 0, d: 0}
    limits: {position_deg: [-170, 170], velocity_deg_s: 184, acceleration_rad_s2: 10, torque: 38}
    friction: {coulomb_pos: 0.2954, coulomb_neg: -0.2961, viscous: 0}
    link:
      name: link7
      mass: 0.108688241139613
      com: [0.0, 0.0, 0.0621853244]
      inertia_com: {xx: 4.17908738e-05, yy: 4.17908738e-05, zz: 7.00756879e-05, xy: 0.0, xz: 0.0, yz: 0.0}
known_zero:
  - {links: [1], parameters: [XX, XY, XZ, YY, YZ, MX, MY, MZ, M, IA]}
  - {links: [2, 3, 4, 5, 6, 7], parameters: [XY, XZ, MX, IA]}
