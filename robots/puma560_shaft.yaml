# The PUMA 560 of robots/puma560.yaml holding the aluminium shaft of the thesis's Section
# 5.4.2 ("the end-effector of the robot was holding an aluminum shaft with a mass of
# 2.86 kg"): the robot the two human-arm strikes of host_sim/scenes/ch5-puma-shaft.yaml run
# on, with a detector model that knows the shaft (a payload the compiled model did not know
# would be a model error of about 20 N m on joint 2, beyond any threshold of Table 5.3).
#
# The shaft's SHAPE AND GRIP ARE ASSUMED (the thesis gives only the mass and a picture): a
# solid aluminium cylinder (2700 kg/m^3) of 50 mm diameter and 0.54 m length (2.863 kg;
# 2.86 kg taken), held at one end along link 6's z axis (the approach direction), from
# 0.06 m past the wrist centre to 0.60 m. About its centre, with m = 2.86, r = 0.025,
# L = 0.54: Ixx = Iyy = m (3 r^2 + L^2) / 12 = 0.069945, Izz = m r^2 / 2 = 0.00089375.
format: tauguard-robot-1
name: puma560_shaft
description: Unimation PUMA 560 holding a 2.86 kg aluminium shaft (thesis section 5.4.2)
extends: puma560.yaml
tool:
  name: aluminium shaft
  mass: 2.86
  com: [0, 0, 0.33]
  inertia_com: {xx: 0.069945, yy: 0.069945, zz: 0.00089375, xy: 0, xz: 0, yz: 0}
  source: "mass: thesis section 5.4.2; shape, grip and inertia: assumed (see above)"
