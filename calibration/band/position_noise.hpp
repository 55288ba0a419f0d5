// What the estimator sees instead of the true angle: encoder quantisation and/or additive
// white Gaussian noise (the thesis's Table 3.1 procedure adds "a white noise to the
// trajectory signal"; a real encoder quantises). Seeded, and the same numbers on every
// platform: std::normal_distribution is implementation-defined, so the Gaussian draws are
// a Box-Muller transform of std::mt19937_64's (standard-specified) output.
#pragma once

#include <cstdint>
#include <random>

namespace tauguard::calibration::band {

struct NoiseModel {
  double counts_per_rev = 0;  // encoder resolution; 0: no quantisation
  double sigma = 0;           // rad, standard deviation of the white noise; 0: none
  std::uint64_t seed = 1;
};

// Throws std::invalid_argument naming the field and value for a negative or non-finite one.
void check_noise_model(const NoiseModel& m);

class PositionNoise {
 public:
  explicit PositionNoise(const NoiseModel& m);
  // The measured angle for the true angle q: noise added first, then quantised to the
  // nearest count (noise on the shaft's true angle, read by the encoder), as host_sim's
  // plant quantises (plant/sensors.cpp, round to nearest).
  double measure(double q);

 private:
  double gaussian();
  NoiseModel m_;
  double step_ = 0;  // rad per count
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0;
};

}  // namespace tauguard::calibration::band
