#include "tauguard/calibration/band/detector_estimator.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "tauguard/firmware/detector/config.hpp"
#include "tauguard/firmware/detector/detector.hpp"
#include "tauguard/firmware/detector/parameters.hpp"

namespace tauguard::calibration::band {
namespace {

namespace det = ::tauguard::detector;

// A model binding (model_binding.hpp's interface) whose model terms are all zero. The state
// estimate runs before, and independently of, every model call, so the detector's q-hat-dot
// and q-hat-ddot are exactly those of a real robot's detector with the same filter and
// period; this binding only lets them be run for any joint count without a generated model.
template <int N>
struct EstimateOnlyModel {
  static constexpr int kDof = N;
  using V = double[N];
  static void observer_terms(const V&, const V&, V& p, V& ctqd, V& g, ::tauguard::fx::Status&) {
    for (int i = 0; i < N; ++i) p[i] = ctqd[i] = g[i] = 0;
  }
  static void inverse_dynamics(const V&, const V&, const V&, V& tau, ::tauguard::fx::Status&) {
    for (int i = 0; i < N; ++i) tau[i] = 0;
  }
  static void model_band(const V&, const V&, const V&, V& band, ::tauguard::fx::Status&) {
    for (int i = 0; i < N; ++i) band[i] = 0;
  }
  static void observer_and_model_terms(const V&, const V&, const V&, V& p, V& ctqd, V& g, V& tau, V& band,
                                       ::tauguard::fx::Status&) {
    for (int i = 0; i < N; ++i) p[i] = ctqd[i] = g[i] = tau[i] = band[i] = 0;
  }
  static constexpr int kPayloadOutputs = 10 * N;  // never called: the estimator's Config has no payload
  static void payload_observer_regressor(const V&, const V&, double (&y)[3 * kPayloadOutputs], ::tauguard::fx::Status&) {
    for (double& v : y) v = 0;
  }
  static void payload_regressor(const V&, const V&, const V&, double (&y)[kPayloadOutputs], ::tauguard::fx::Status&) {
    for (double& v : y) v = 0;
  }
};

template <int N>
class DetectorEstimator final : public StateEstimator {
 public:
  DetectorEstimator(const det::SosDesign& filter, double sample_time)
      : config_(std::make_unique<det::Config<det::DoubleArith, N>>(configure(filter, sample_time))),
        detector_(std::make_unique<det::Detector<det::DoubleArith, EstimateOnlyModel<N>>>(*config_)) {}

  void step(const double* q, double* qd, double* qdd) override {
    det::Input<det::DoubleArith, N> in;
    in.sequence = ++sequence_;  // every sample fresh: the monitor never skips one
    for (int j = 0; j < N; ++j) in.q[j] = q[j];
    const auto& out = detector_->step(in);
    for (int j = 0; j < N; ++j) {
      qd[j] = out.qd[j];
      qdd[j] = out.qdd[j];
    }
  }
  int dof() const override { return N; }

 private:
  // Only what the state estimate reads matters; no family is enabled, and the monitors'
  // limits (left at 0) only raise fault bits, which do not touch the estimate.
  static det::Config<det::DoubleArith, N> configure(const det::SosDesign& filter, double sample_time) {
    auto p = std::make_unique<det::Parameters<N>>();
    p->sample_time = sample_time;
    p->velocity_filter = filter;
    p->acceleration_filter = filter;
    return det::quantize<det::DoubleArith>(*p);
  }

  // Both on the heap: with its velocity tables a Config is tens of kB.
  std::unique_ptr<det::Config<det::DoubleArith, N>> config_;
  std::unique_ptr<det::Detector<det::DoubleArith, EstimateOnlyModel<N>>> detector_;
  std::uint32_t sequence_ = 0;
};

template <int N>
std::unique_ptr<StateEstimator> make_if(int n, const det::SosDesign& filter, double sample_time) {
  if constexpr (N > kMaxEstimatorDof) {
    throw std::invalid_argument("a robot with " + std::to_string(n) + " joints: the estimator is built for 1.." +
                                std::to_string(kMaxEstimatorDof));
  } else {
    if (n == N) return std::make_unique<DetectorEstimator<N>>(filter, sample_time);
    return make_if<N + 1>(n, filter, sample_time);
  }
}

}  // namespace

std::unique_ptr<StateEstimator> make_detector_estimator(int n, const det::SosDesign& filter, double sample_time) {
  if (!(sample_time > 0)) throw std::invalid_argument("sample time must be > 0 s, got " + std::to_string(sample_time));
  if (n < 1) throw std::invalid_argument("a robot with " + std::to_string(n) + " joints");
  return make_if<1>(n, filter, sample_time);
}

}  // namespace tauguard::calibration::band
