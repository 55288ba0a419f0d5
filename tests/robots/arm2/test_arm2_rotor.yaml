# The two-joint test arm of test_arm2.yaml with large reflected rotor inertias (2.6 kg m^2 on
# the shoulder, the figure the issue gives for the first joints of a common 6-joint cobot, and
# 1.3 kg m^2 on the elbow), everything else the same: the robot of the test that the
# torque-sensor observer r_s is unchanged by the rotors (tests/robots/test_rotor_inertia_split.cpp).
# A full copy rather than an `extends` (which takes a tool only), the numbers otherwise those of
# test_arm2.yaml: made-up numbers of a plausible small arm:
# two aluminium links of 0.4 m and 0.3 m, 2.0 kg and 1.2 kg with their centres of mass
# mid-link, joint axes horizontal (gravity along -y of the base frame, the links in its x-y
# plane).
format: tauguard-robot-1
name: test_arm2_rotor
description: two-joint planar test arm with large rotor inertias (made-up parameters)
gravity: [0, -9.81, 0]
convention: standard_dh
joints:
  - name: shoulder
    dh: {alpha_rad: 0, a: 0.4, d: 0}
    limits: {position_deg: [-170, 170], velocity_rad_s: 2, acceleration_rad_s2: 20, torque: 40}
    friction: {coulomb_pos: 0.8, coulomb_neg: -0.8, viscous: 0.5}
    link:
      name: upper
      mass: 2.0
      com: [-0.2, 0, 0]
      inertia_com: {xx: 0.002, yy: 0.028, zz: 0.028, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 2.6
  - name: elbow
    dh: {alpha_rad: 0, a: 0.3, d: 0}
    limits: {position_deg: [-150, 150], velocity_rad_s: 2, acceleration_rad_s2: 20, torque: 20}
    friction: {coulomb_pos: 0.4, coulomb_neg: -0.4, viscous: 0.2}
    link:
      name: forearm
      mass: 1.2
      com: [-0.15, 0, 0]
      inertia_com: {xx: 0.001, yy: 0.0095, zz: 0.0095, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 1.3
