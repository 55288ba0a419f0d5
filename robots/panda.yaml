# Franka Emika Panda for tauguard: the feasible parameters Gaz et al. identified on a real robot.
#
# Source of every number: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca,
#   "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters
#   Using Penalty-Based Optimization", IEEE Robotics and Automation Letters 4(4):4147-4154, 2019,
#   and its supplementary material (revised Oct 15th 2019), as transcribed in
#   ../shared/reference/robots/panda_gaz2019.yaml (tests cannot read it; each value here equals it).
# Kinematics: Craig's modified DH, row i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i), theta
#   offsets 0: the authors' matlab/utils/Load_Franka_DH.m (marcocognetti/FrankaEmikaPandaDynModel),
#   the same table as Franka's own documentation. Its eighth row, the flange (d = 0.107, fixed),
#   is not part of the 7-joint chain; link 7's frame is the MDH frame of joint 7.
# Inertia (mass, com, inertia_com): the feasible estimate p_hat of the supplementary material's
#   Tables VIII and IX, in the MDH link frames: com in link frame i, inertia about the COM with
#   link-frame axes, xy etc. the tensor's own entries (xy = -sum m x y), which is how tauguard
#   reads inertia_com. The same 70 numbers are in the authors' matlab/ConvertDynPars2VREP/
#   DynPars2VREP.m ("the values reported in tables VIII and IX"), which treats them so: it moves
#   each tensor to the link frame by the parallel-axis theorem (utils/GeneralizedSteiner.m).
#   Link 1's c_z does not enter the dynamics (the paper marks it '*'); 0 here, as there. Rotor
#   inertia is not part of Gaz's model (the Panda's torques are measured at the link): 0.
# Gravity: base z up, 9.80665 m/s^2, standard gravity, the g0 of the authors' own model code
#   (matlab/dyn_model_panda/get_GravityVector.m); the paper does not state it, and
#   panda_gaz2019.yaml assumed 9.81. (That code's coefficients come from an earlier parameter
#   set, January 2019, so they cannot cross-check the inertial values below.)
# Limits: Franka's published joint limits (position, velocity, acceleration as the authors'
#   trajectory generator used them) and torque limits (87 N m joints 1-4, 12 N m joints 5-7, from
#   Franka's control-parameters documentation), as collected in panda_gaz2019.yaml.
# Friction: the sigmoid of the paper's Table I, link side (the joint's whole friction as the
#   link-side torque sensors see it), per joint
#     tau_f(qd) = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3));
#   phi1, phi2, phi3 are also, to every digit, the fp matrix of the authors'
#   matlab/dyn_model_panda/get_FrictionTorque.m (docs/robot-description.md, "Friction").
#   coulomb_pos and coulomb_neg are DERIVED, not published: the sigmoid's limits phi1 (1 - s0) and
#   -phi1 s0, s0 = 1 / (1 + exp(-phi2 phi3)), rounded to 1e-6 N m, with viscous 0 (the sigmoid
#   saturates): the plain Coulomb reading for tools that do not evaluate the sigmoid
#   (tests/codegen/test_robot_description.cpp recomputes them). Gaz's linear alternative (Table
#   III, fv qd + fc sgn(qd) + fo) is not used: its joint 2 has C+ = fc + fo = -0.0043 N m and its
#   joint 6 a negative viscous coefficient (fv = -0.0132 N m s/rad), no dissipative friction.
format: tauguard-robot-1
name: panda
description: Franka Emika Panda (7 revolute joints), Gaz et al. 2019 feasible parameters
gravity: [0, 0, -9.80665]
convention: modified_dh
joints:
  - name: joint1
    dh: {alpha_rad: 0, a: 0, d: 0.333}
    limits: {position_rad: [-2.8973, 2.8973], velocity_rad_s: 2.175, acceleration_rad_s2: 15, torque: 87}
    friction:
      coulomb_pos: 0.245543
      coulomb_neg: -0.300607
      viscous: 0
      sigmoid: {phi1: 0.54615, phi2: 5.1181, phi3: 0.039533}
    link:
      name: link1
      mass: 4.970684
      com: [3.875e-03, 2.081e-03, 0]
      inertia_com: {xx: 7.0337e-01, yy: 7.0661e-01, zz: 9.1170e-03, xy: -1.3900e-04, xz: 6.7720e-03, yz: 1.9169e-02}
  - name: joint2
    dh: {alpha_rad: -1.5707963267948966, a: 0, d: 0}
    limits: {position_rad: [-1.7628, 1.7628], velocity_rad_s: 2.175, acceleration_rad_s2: 7.5, torque: 87}
    friction:
      coulomb_pos: 0.385188
      coulomb_neg: -0.487052
      viscous: 0
      sigmoid: {phi1: 0.87224, phi2: 9.0657, phi3: 0.025882}
    link:
      name: link2
      mass: 0.646926
      com: [-3.141e-03, -2.872e-02, 3.495e-03]
      inertia_com: {xx: 7.9620e-03, yy: 2.8110e-02, zz: 2.5995e-02, xy: -3.9250e-03, xz: 1.0254e-02, yz: 7.0400e-04}
  - name: joint3
    dh: {alpha_rad: 1.5707963267948966, a: 0, d: 0.316}
    limits: {position_rad: [-2.8973, 2.8973], velocity_rad_s: 2.175, acceleration_rad_s2: 10, torque: 87}
    friction:
      coulomb_pos: 0.393804
      coulomb_neg: -0.246876
      viscous: 0
      sigmoid: {phi1: 0.64068, phi2: 10.136, phi3: -0.046070}
    link:
      name: link3
      mass: 3.228604
      com: [2.7518e-02, 3.9252e-02, -6.6502e-02]
      inertia_com: {xx: 3.7242e-02, yy: 3.6155e-02, zz: 1.0830e-02, xy: -4.7610e-03, xz: -1.1396e-02, yz: -1.2805e-02}
  - name: joint4
    dh: {alpha_rad: 1.5707963267948966, a: 0.0825, d: 0}
    limits: {position_rad: [-3.0718, -0.0698], velocity_rad_s: 2.175, acceleration_rad_s2: 12.5, torque: 87}
    friction:
      coulomb_pos: 0.575203
      coulomb_neg: -0.704197
      viscous: 0
      sigmoid: {phi1: 1.2794, phi2: 5.5903, phi3: 0.036194}
    link:
      name: link4
      mass: 3.587895
      com: [-5.317e-02, 1.04419e-01, 2.7454e-02]
      inertia_com: {xx: 2.5853e-02, yy: 1.9552e-02, zz: 2.8323e-02, xy: 7.7960e-03, xz: -1.3320e-03, yz: 8.6410e-03}
  - name: joint5
    dh: {alpha_rad: -1.5707963267948966, a: -0.0825, d: 0.384}
    limits: {position_rad: [-2.8973, 2.8973], velocity_rad_s: 2.61, acceleration_rad_s2: 15, torque: 12}
    friction:
      coulomb_pos: 0.373785
      coulomb_neg: -0.465255
      viscous: 0
      sigmoid: {phi1: 0.83904, phi2: 8.3469, phi3: 0.026226}
    link:
      name: link5
      mass: 1.225946
      com: [-1.1953e-02, 4.1065e-02, -3.8437e-02]
      inertia_com: {xx: 3.5549e-02, yy: 2.9474e-02, zz: 8.6270e-03, xy: -2.1170e-03, xz: -4.0370e-03, yz: 2.2900e-04}
  - name: joint6
    dh: {alpha_rad: 1.5707963267948966, a: 0, d: 0}
    limits: {position_rad: [-0.0175, 3.7525], velocity_rad_s: 2.61, acceleration_rad_s2: 20, torque: 12}
    friction:
      coulomb_pos: 0.178529
      coulomb_neg: -0.124481
      viscous: 0
      sigmoid: {phi1: 0.30301, phi2: 17.133, phi3: -0.021047}
    link:
      name: link6
      mass: 1.666555
      com: [6.0149e-02, -1.4117e-02, -1.0517e-02]
      inertia_com: {xx: 1.9640e-03, yy: 4.3540e-03, zz: 5.4330e-03, xy: 1.0900e-04, xz: -1.1580e-03, yz: 3.4100e-04}
  - name: joint7
    dh: {alpha_rad: 1.5707963267948966, a: 0.088, d: 0}
    limits: {position_rad: [-2.8973, 2.8973], velocity_rad_s: 2.61, acceleration_rad_s2: 20, torque: 12}
    friction:
      coulomb_pos: 0.277260
      coulomb_neg: -0.287630
      viscous: 0
      sigmoid: {phi1: 0.56489, phi2: 10.336, phi3: 0.0035526}
    link:
      name: link7
      mass: 0.735522
      com: [1.0517e-02, -4.252e-03, 6.1597e-02]
      inertia_com: {xx: 1.2516e-02, yy: 1.0027e-02, zz: 4.8150e-03, xy: -4.2800e-04, xz: -1.1960e-03, yz: -7.4100e-04}
