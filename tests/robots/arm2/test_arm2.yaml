# A two-joint arm that moves in the vertical plane, for the test that adds a robot from
# outside the repository's robot folders (tests/robots/CMakeLists.txt copies these files to
# the build tree and adds the robot from there). Made-up numbers of a plausible small arm:
# two aluminium links of 0.4 m and 0.3 m, 2.0 kg and 1.2 kg with their centres of mass
# mid-link, joint axes horizontal (gravity along -y of the base frame, the links in its x-y
# plane).
format: tauguard-robot-1
name: test_arm2
description: two-joint planar test arm (made-up parameters)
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
      rotor_inertia: 0.05
  - name: elbow
    dh: {alpha_rad: 0, a: 0.3, d: 0}
    limits: {position_deg: [-150, 150], velocity_rad_s: 2, acceleration_rad_s2: 20, torque: 20}
    friction: {coulomb_pos: 0.4, coulomb_neg: -0.4, viscous: 0.2}
    link:
      name: forearm
      mass: 1.2
      com: [-0.15, 0, 0]
      inertia_com: {xx: 0.001, yy: 0.0095, zz: 0.0095, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.02
