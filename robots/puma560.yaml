# PUMA 560 for tauguard: the Armstrong/Khatib/Burdick-derived set as encoded by P. Corke's
# Robotics Toolbox (mdl_puma560.m), transcribed in ../shared/reference/robots/puma560.yaml.
#
# Kinematics: standard (distal) DH, A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), d1 = 0 (base
#   frame at shoulder height, the MATLAB variant).
# Inertia: COM in link frame i, inertia about the COM with frame-i axes.
#   Link 1 is lumped (m = 0, only Iyy = 0.35 about the joint-1 axis); link 3's published
#   principal moments violate the triangle inequality by 0.0075 kg m^2. Both are declared
#   'lumped' so that tauguard accepts them as published instead of rejecting them.
# Rotor inertia: link-side Jm G^2; friction: link-side Coulomb Tc |G| (C+ / C-) and viscous
#   B G^2, all as derived in puma560.yaml from Corke's motor-side values.
# Limits: positions from Wang & Chen (1991) via mdl_puma560.m.
#   VELOCITY AND ACCELERATION LIMITS ARE ASSUMED (no source in puma560.yaml gives them):
#   3 rad/s and 10 rad/s^2 on every joint, design bounds for tauguard's range analysis.
#   TORQUE LIMITS ARE ASSUMED too: 97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m, figures quoted
#   in the trajectory-optimisation literature for the PUMA 560, not in puma560.yaml's sources.
# LuGre (joints 1-3, the joints of the thesis's Chapter 5 simulation): ASSUMED parameters;
#   the thesis gives none. F_c is the mean of |C+| and |C-|, F_s = 1.2 F_c, sigma2 the
#   viscous coefficient, sigma0 = 1e4 N m/rad, sigma1 = 100 N m s/rad, v_s = 0.05 rad/s.
format: tauguard-robot-1
name: puma560
description: Unimation PUMA 560 (6 revolute joints), Corke/Armstrong parameters
gravity: [0, 0, -9.81]
convention: standard_dh
joints:
  - name: joint1
    dh: {alpha_rad: 1.5707963267948966, a: 0, d: 0}
    limits: {position_deg: [-160, 160], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 97.6}
    friction:
      coulomb_pos: 24.7314
      coulomb_neg: -27.2358
      viscous: 5.8018
      lugre: {sigma0: 10000, sigma1: 100, sigma2: 5.8018, coulomb: 25.9836, stiction: 31.18032, stribeck_velocity: 0.05}
    link:
      name: link1
      mass: 0
      com: [0, 0, 0]
      inertia_com: {xx: 0, yy: 0.35, zz: 0, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.7840
      lumped: "Armstrong et al. give no mass for link 1; only the inertia about the joint-1 axis matters"
  - name: joint2
    dh: {alpha_rad: 0, a: 0.4318, d: 0}
    limits: {position_deg: [-45, 225], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 186.4}
    friction:
      coulomb_pos: 13.5847
      coulomb_neg: -7.6549
      viscous: 9.4969
      lugre: {sigma0: 10000, sigma1: 100, sigma2: 9.4969, coulomb: 10.6198, stiction: 12.74376, stribeck_velocity: 0.05}
    link:
      name: link2
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia_com: {xx: 0.13, yy: 0.524, zz: 0.539, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 2.3248
  - name: joint3
    dh: {alpha_rad: -1.5707963267948966, a: 0.0203, d: 0.15005}
    limits: {position_deg: [-225, 45], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 89.4}
    friction:
      coulomb_pos: 7.0892
      coulomb_neg: -5.6392
      viscous: 3.9804
      lugre: {sigma0: 10000, sigma1: 100, sigma2: 3.9804, coulomb: 6.3642, stiction: 7.63704, stribeck_velocity: 0.05}
    link:
      name: link3
      mass: 4.8
      com: [-0.0203, -0.0141, 0.070]
      inertia_com: {xx: 0.066, yy: 0.086, zz: 0.0125, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.5769
      lumped: "published principal moments 0.0125 + 0.066 < 0.086 (triangle inequality fails by 0.0075)"
  - name: joint4
    dh: {alpha_rad: 1.5707963267948966, a: 0, d: 0.4318}
    limits: {position_deg: [-110, 170], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 24.2}
    friction: {coulomb_pos: 0.8516, coulomb_neg: -1.2850, viscous: 0.4116}
    link:
      name: link4
      mass: 0.82
      com: [0, 0.019, 0]
      inertia_com: {xx: 1.8e-3, yy: 1.3e-3, zz: 1.8e-3, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.1908
  - name: joint5
    dh: {alpha_rad: -1.5707963267948966, a: 0, d: 0}
    limits: {position_deg: [-100, 100], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 20.1}
    friction: {coulomb_pos: 0.6660, coulomb_neg: -1.0429, viscous: 0.4273}
    link:
      name: link5
      mass: 0.34
      com: [0, 0, 0]
      inertia_com: {xx: 0.3e-3, yy: 0.4e-3, zz: 0.3e-3, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.1707
  - name: joint6
    dh: {alpha_rad: 0, a: 0, d: 0}
    limits: {position_deg: [-266, 266], velocity_rad_s: 3, acceleration_rad_s2: 10, torque: 21.3}
    friction: {coulomb_pos: 0.3037, coulomb_neg: -0.8052, viscous: 0.2158}
    link:
      name: link6
      mass: 0.09
      com: [0, 0, 0.032]
      inertia_com: {xx: 0.15e-3, yy: 0.15e-3, zz: 0.04e-3, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.1941
