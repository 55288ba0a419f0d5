# The model band of the Franka Emika Panda (robots/panda.yaml): ASSUMED, as the PUMA's
# (robots/puma560_model_band.yaml). Gaz et al. 2019 give no B_Q (it depends on the
# detector's filter) and no parameter uncertainty: B_Q the LWR's of thesis Table 3.1 (the
# same filter assumed), B_theta 10 %, tighter than the PUMA's 15 % because the parameters
# were identified on a real Panda.
format: tauguard-model-band-1
robot: panda
B_Q:
  qdd: 0.37725            # rad/s^2, every joint
  qd_products: 4.818e-5   # rad^2/s^2, every pair
  qd_squares: 4.9527e-5   # rad^2/s^2, every joint
B_theta:
  relative: 0.10
cross_term: bound
velocity_terms: bound
source: "assumed: B_Q the LWR's of thesis Table 3.1 (same filter assumed); B_theta 10 % of Gaz et al. 2019's identified values"
