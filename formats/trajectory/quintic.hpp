// The rest-to-rest quintic, the building block of every tauguard trajectory: it starts and
// ends with zero velocity and acceleration, so segments joined at rest are continuous up to
// the acceleration without any coupling between segments.
#pragma once

namespace tauguard::sim {

// s(u) = 10u^3 - 15u^4 + 6u^5 on u in [0, 1] and its first two derivatives with respect to u.
// s(0) = 0, s(1) = 1, s'(0) = s'(1) = s''(0) = s''(1) = 0. u is clamped to [0, 1].
struct Blend {
  double s, ds, dds;
};
Blend quintic_blend(double u);

// Integral of s from 0 to u (2.5u^4 - 3u^5 + u^6; equals 1/2 at u = 1): the position of a
// velocity that is blended from 0 to 1 by s, used by the sweeps' accelerations.
double quintic_blend_integral(double u);

struct ScalarMotion {
  double q, qd, qdd;
};
// From q0 (at t = 0) to q1 (at t = T) at rest at both ends; holds q0 before 0 and q1 after T.
ScalarMotion rest_to_rest_quintic(double q0, double q1, double T, double t);

// Closed-form peaks of a rest-to-rest quintic over distance D and time T: s' peaks at u = 1/2
// with 15/8, s'' at u = 1/2 -+ sqrt(3)/6 with 10/sqrt(3).
double quintic_peak_velocity(double distance, double T);      // 15 |D| / (8 T)
double quintic_peak_acceleration(double distance, double T);  // 10 |D| / (sqrt(3) T^2)
// The shortest T whose peaks stay within v_max and a_max (both > 0).
double quintic_min_duration(double distance, double v_max, double a_max);

}  // namespace tauguard::sim
