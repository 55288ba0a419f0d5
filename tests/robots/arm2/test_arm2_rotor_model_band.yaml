# The model band of the test arm with large rotors (test_arm2_rotor.yaml), as test_arm2's: the LWR's B_Q of thesis Table 3.1 (same filter assumed)
# and 10 % parameter error, assumed as for the PUMA (robots/puma560_model_band.yaml).
format: tauguard-model-band-1
robot: test_arm2_rotor
B_Q:
  qdd: 0.37725
  qd_products: 4.818e-5
  qd_squares: 4.9527e-5
B_theta:
  relative: 0.10
cross_term: bound
velocity_terms: bound
source: "assumed, for a test"
