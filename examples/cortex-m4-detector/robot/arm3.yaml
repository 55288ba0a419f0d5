# A three-joint arm of the example's own (made-up numbers of a plausible small arm): a base
# that turns about the vertical, a shoulder and an elbow about horizontal axes; aluminium
# links of 0.35 m and 0.25 m with their centres of mass mid-link.
format: tauguard-robot-1
name: arm3
description: three-joint example arm (made-up parameters)
gravity: [0, 0, -9.81]
convention: standard_dh
joints:
  - name: base
    dh: {alpha_rad: 1.5707963267948966, a: 0, d: 0.3}
    limits: {position_deg: [-170, 170], velocity_rad_s: 2, acceleration_rad_s2: 20, torque: 60}
    friction: {coulomb_pos: 1.0, coulomb_neg: -1.0, viscous: 0.5}
    link:
      name: turret
      mass: 3.0
      com: [0, -0.1, 0]
      inertia_com: {xx: 0.02, yy: 0.012, zz: 0.02, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.08
  - name: shoulder
    dh: {alpha_rad: 0, a: 0.35, d: 0}
    limits: {position_deg: [-120, 120], velocity_rad_s: 2, acceleration_rad_s2: 20, torque: 60}
    friction: {coulomb_pos: 0.8, coulomb_neg: -0.8, viscous: 0.4}
    link:
      name: upper arm
      mass: 2.2
      com: [-0.175, 0, 0]
      inertia_com: {xx: 0.002, yy: 0.024, zz: 0.024, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.06
  - name: elbow
    dh: {alpha_rad: 0, a: 0.25, d: 0}
    limits: {position_deg: [-150, 150], velocity_rad_s: 2.5, acceleration_rad_s2: 20, torque: 30}
    friction: {coulomb_pos: 0.4, coulomb_neg: -0.4, viscous: 0.2}
    link:
      name: forearm
      mass: 1.2
      com: [-0.125, 0, 0]
      inertia_com: {xx: 0.001, yy: 0.0068, zz: 0.0068, xy: 0, xz: 0, yz: 0}
      rotor_inertia: 0.02
