# The model band of the example arm (docs/detector-file.md): the LWR's B_Q of thesis Table
# 3.1 (the same velocity filter assumed) and 10 % parameter error, assumed.
format: tauguard-model-band-1
robot: arm3
B_Q:
  qdd: 0.37725
  qd_products: 4.818e-5
  qd_squares: 4.9527e-5
B_theta:
  relative: 0.10
cross_term: bound
velocity_terms: bound
source: "assumed, for the example"
