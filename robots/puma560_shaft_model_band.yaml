# Model band of the PUMA 560 holding the shaft (robots/puma560_shaft.yaml): the same
# assumptions as robots/puma560_model_band.yaml, whose comments say where each comes from
# (B_Q the LWR's of thesis Table 3.1, B_theta 15 % after Section 5.4; cross and velocity
# terms replaced by their proven bounds). The shaft's own parameters carry the same 15 %.
format: tauguard-model-band-1
robot: puma560_shaft
B_Q:
  qdd: 0.37725            # rad/s^2, every joint
  qd_products: 4.818e-5   # rad^2/s^2, every pair
  qd_squares: 4.9527e-5   # rad^2/s^2, every joint
B_theta:
  relative: 0.15
cross_term: bound
velocity_terms: bound
source: "assumed, as robots/puma560_model_band.yaml (B_Q the LWR's of thesis Table 3.1; B_theta 15 % after thesis section 5.4)"
