# Model band of the PUMA 560 (robots/puma560.yaml): the bounds of the model-based collision
# threshold B_c (thesis eq. 3.36). Format: docs/robot-description.md, "Model band".
#
# B_Q: ASSUMED. The thesis gives no B_Q for the PUMA (its chapter 5 is a simulation with
#   time-variant thresholds, not eq. 3.36). The values are the LWR's (thesis Table 3.1,
#   largest of each group over the three trajectories): they assume the same kind of
#   velocity and acceleration estimation (a 5th-order Butterworth filter on the joint
#   positions) and trajectories of similar frequency content. Replace them with values
#   measured on the PUMA's own filter as in section 3.6.1.
# B_theta: 15 % of every base parameter. Section 5.4 of the thesis simulates the PUMA with
#   "an estimation of the inertia parameters within 15 % error"; that figure is for the
#   classical parameters, and a base parameter that regroups several of them with
#   cancelling signs can have a larger relative error, so this is an assumption as well.
format: tauguard-model-band-1
robot: puma560
B_Q:
  qdd: 0.37725            # rad/s^2, every joint
  qd_products: 4.818e-5   # rad^2/s^2, every pair
  qd_squares: 4.9527e-5   # rad^2/s^2, every joint
B_theta:
  relative: 0.15
# The cross term sum_p sum_k |Y_kjp(q)| B_Q[k] B_theta[p] (products of two small bounds):
# replaced by its proven bound over the declared position ranges (docs/model-derivation.md).
cross_term: bound
# The velocity terms of the first sum, sum over k = qd_i qd_j, qd_i^2 of |Y_kj(q) theta_b| B_Q[k]
# (Coriolis and centrifugal coefficients times B_Q ~ 5e-5): replaced by their proven bound over
# the declared position ranges (docs/model-derivation.md).
velocity_terms: bound
source: "assumed: B_Q the LWR's of thesis Table 3.1 (same filter assumed); B_theta 15 % after thesis section 5.4"
