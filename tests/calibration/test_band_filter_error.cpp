// B_Q on a sinusoid against the filter's frequency response: in steady state the detector's
// estimate of q = A sin(w t) is A |G(e^{jwT})| sin(w t + arg G) with
//   G_v(z) = H(z) (1 - z^-1) / T            (difference, velocity filter)
//   G_a(z) = H(z)^2 (1 - z^-1)^2 / T^2      (and again through the acceleration filter),
// so the largest errors are A |G_v - j w| and A |G_a + w^2|. H is evaluated here from the
// design's section coefficients in complex arithmetic (not by running the filter), and its
// magnitude is checked against the Butterworth closed form 1 / sqrt(1 + (tan(pi f/fs)/K)^(2n)).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "tauguard/calibration/band/filter_catalogue.hpp"
#include "tauguard/calibration/band/q_error_run.hpp"
#include "tauguard/calibration/band/startup_transient.hpp"
#include "band_test_trajectories.hpp"

namespace band = tauguard::calibration::band;
using cd = std::complex<double>;

namespace {

cd response(const tauguard::detector::SosDesign& d, double w, double T) {
  const cd z1 = std::exp(cd(0, -w * T));  // z^-1
  cd h = 1;
  for (int s = 0; s < d.sections; ++s) {
    const auto& c = d.section[s];
    h *= (c.b0 + c.b1 * z1 + c.b2 * z1 * z1) / (1.0 + c.a1 * z1 + c.a2 * z1 * z1);
  }
  return h;
}

struct Case {
  const char* filter;
  double f_hz;
};

class SineError : public ::testing::TestWithParam<Case> {};

TEST_P(SineError, MatchesFrequencyResponse) {
  const band::NamedFilter& nf = band::filter_named(GetParam().filter);
  const double T = 1.0 / nf.rate_hz, f = GetParam().f_hz, w = 2 * M_PI * f;
  // Closed-form Butterworth magnitude: the design under test is the one we think it is.
  const double K = std::tan(M_PI * nf.cutoff_hz / nf.rate_hz);
  const double closed = 1.0 / std::sqrt(1.0 + std::pow(std::tan(M_PI * f / nf.rate_hz) / K, 2 * nf.order));
  const cd H = response(*nf.design, w, T);
  ASSERT_NEAR(std::abs(H), closed, 1e-9);

  const double A1 = 0.3, A2 = 0.05;
  band::testing::SineTrajectory tr({0.1, -0.2}, {A1, A2}, f, 3.0);
  band::RunSettings s;
  s.filter = nf.design;
  s.sample_time = T;
  const band::RunResult r = band::measure_q_errors(tr, s);
  ASSERT_FALSE(r.starts_at_rest);
  ASSERT_GT(r.skipped_s, 0.0);

  const cd d = 1.0 - std::exp(cd(0, -w * T));
  const double ev = std::abs(H * d / T - cd(0, w));
  const double ea = std::abs(H * H * d * d / (T * T) + w * w);
  // Sampled maxima of a sinusoid fall short of its amplitude by at most 1 - cos(w T / 2).
  const double sampling = 1 - std::cos(w * T / 2) + 1e-9;
  for (int j = 0; j < 2; ++j) {
    const double A = j == 0 ? A1 : A2;
    EXPECT_NEAR(r.bounds.qd[static_cast<std::size_t>(j)].value / (A * ev), 1.0, sampling + 1e-6) << "joint " << j;
    EXPECT_NEAR(r.bounds.qdd[static_cast<std::size_t>(j)].value / (A * ea), 1.0, sampling + 1e-6) << "joint " << j;
  }
  // The errors are the filter's lag, large at these frequencies: a few percent of the signal at least.
  EXPECT_GT(ev, 0.02 * w);
}

INSTANTIATE_TEST_SUITE_P(Band, SineError,
                         ::testing::Values(Case{"butterworth5_20hz_1khz", 2.0}, Case{"butterworth5_20hz_1khz", 7.0},
                                           Case{"butterworth5_20hz_333hz", 3.0}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.filter) + "_" + std::to_string(static_cast<int>(i.param.f_hz)) +
                                  "hz";
                         });

// The start-up transient: what it measures is what a trajectory starting in motion shows.
TEST(BandTransient, ExcludesTheStartUpAndOnlyThat) {
  const band::NamedFilter& nf = band::filter_named("butterworth5_20hz_1khz");
  const double T = 1e-3;
  const int k = band::startup_transient_samples(*nf.design, T);
  // Slowest pole radius ~0.962 (time constant ~26 samples): 1e-6 takes ~18 of them (468 samples).
  EXPECT_GT(k, 250);
  EXPECT_LT(k, 600);
  band::testing::ConstantVelocityTrajectory tr({0.0}, {1.0}, 1.5);
  band::RunSettings s;
  s.filter = nf.design;
  s.sample_time = T;
  s.skip_s = 0.0;  // compare from the first sample: the start-up is there, v/T through the filter
  EXPECT_GT(band::measure_q_errors(tr, s).bounds.qdd[0].value, 10.0);
  s.skip_s.reset();  // automatic: gone
  const band::RunResult r = band::measure_q_errors(tr, s);
  EXPECT_NEAR(r.skipped_s, k * T, 1e-12);
  EXPECT_LT(r.bounds.qdd[0].value, 1e-4);
}

}  // namespace
