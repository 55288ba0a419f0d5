# The model band of the UR5e (robots/ur5e.urdf): ASSUMED, as the PUMA's
# (robots/puma560_model_band.yaml): B_Q the LWR's of thesis Table 3.1 (the same filter
# assumed), B_theta 15 % after thesis section 5.4. Nothing here is measured on a UR5e.
format: tauguard-model-band-1
robot: ur5e
B_Q:
  qdd: 0.37725            # rad/s^2, every joint
  qd_products: 4.818e-5   # rad^2/s^2, every pair
  qd_squares: 4.9527e-5   # rad^2/s^2, every joint
B_theta:
  relative: 0.15
cross_term: bound
velocity_terms: bound
source: "assumed: B_Q the LWR's of thesis Table 3.1 (same filter assumed); B_theta 15 % after thesis section 5.4"
