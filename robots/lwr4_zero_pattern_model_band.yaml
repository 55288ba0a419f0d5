# Model band of the KUKA LWR IV+ with the thesis's Table 2.5 zero pattern
# (robots/lwr4_zero_pattern.yaml): the bounds of the model-based collision threshold B_c
# (thesis eq. 3.36). Format: docs/robot-description.md, "Model band".
#
# B_Q: thesis Table 3.1 (../shared/reference/thesis-data.yaml: lwr4.ch3_BQ), computed in the
#   case study of section 3.6.1 by adding white noise to the trajectory and estimating
#   velocity and acceleration with the 5th-order Butterworth filter of the LWR setup. Only
#   joints 1, 2 and 4 moved there; for them each value is the largest of the three
#   trajectories. THE VALUES FOR JOINTS 3, 5, 6, 7 AND THEIR PAIRS ARE ASSUMED: the largest
#   value of their group in Table 3.1 (the same filter on every joint). The numbers hold for
#   low-frequency trajectories like the thesis's; faster motion needs new ones.
# B_theta: eq. 3.40, the thesis's assumption of 2 % on every base parameter (the thesis
#   identified this 25-parameter set, Table 2.6).
format: tauguard-model-band-1
robot: lwr4_zero_pattern
B_Q:
  # rad/s^2, joints 1..7
  qdd: [0.37725, 0.37717, 0.37725, 0.37717, 0.37725, 0.37725, 0.37725]
  # rad^2/s^2, pairs (1,2) (1,3) ... (1,7) (2,3) ... (6,7); from the table: (1,2), (1,4), (2,4)
  qd_products: [4.818e-5, 4.818e-5, 4.7028e-5, 4.818e-5, 4.818e-5, 4.818e-5,
                4.818e-5, 4.5749e-5, 4.818e-5, 4.818e-5, 4.818e-5,
                4.818e-5, 4.818e-5, 4.818e-5, 4.818e-5,
                4.818e-5, 4.818e-5, 4.818e-5,
                4.818e-5, 4.818e-5,
                4.818e-5]
  # rad^2/s^2, joints 1..7; from the table: joints 1, 2, 4
  qd_squares: [4.9527e-5, 4.6902e-5, 4.9527e-5, 4.5008e-5, 4.9527e-5, 4.9527e-5, 4.9527e-5]
B_theta:
  relative: 0.02
# The cross term sum_p sum_k |Y_kjp(q)| B_Q[k] B_theta[p] (products of two small bounds):
# replaced by its proven bound over the declared position ranges (docs/model-derivation.md).
cross_term: bound
# The velocity terms of the first sum, sum over k = qd_i qd_j, qd_i^2 of |Y_kj(q) theta_b| B_Q[k]
# (Coriolis and centrifugal coefficients times B_Q ~ 5e-5): replaced by their proven bound over
# the declared position ranges (docs/model-derivation.md).
velocity_terms: bound
source: "thesis Table 3.1 (B_Q of joints 1, 2, 4, largest of the three trajectories; the other joints assumed equal to the largest) and eq. 3.40 (2 %)"
