// The fits per joint, the calibration made from them, and the band check of a replay.
#include "tauguard/calibration/fit/fits/fit.hpp"
#include "tauguard/calibration/fit/fits/warning_text.hpp"

#include <algorithm>
#include <cmath>

namespace tauguard::calibration {

void fit_constant(const std::vector<Series>& training, double margin, double margin_sensor, JointFit& out);
void fit_time_variant(const std::vector<Series>& training, const JointCalibration& defaults, const FitOptions& o,
                      JointFit& out, std::vector<std::string>& warnings);
void fit_model_based(const std::vector<Series>& training, double c0, double margin, JointFit& out);

FitResult fit(const std::vector<Series>& training, const RobotDefaults& d, const FitOptions& o) {
  if (training.empty()) throw std::invalid_argument("no training logs");
  for (const Series& s : training) {
    if (s.dof != d.dof) throw std::invalid_argument(s.file + ": " + std::to_string(s.dof) + " joints, robot has " + std::to_string(d.dof));
  }
  for (int j : o.joints) {
    if (j < 0 || j >= d.dof) throw std::invalid_argument("joint " + std::to_string(j + 1) + " outside 1.." + std::to_string(d.dof));
  }
  const bool any_lwr = std::any_of(d.joints.begin(), d.joints.end(), [](const JointCalibration& k) {
    return k.choice(detector::families::TimeVariant::kName, "variant").value_or(false);
  });
  const bool lwr = o.variant == TvVariant::kLwr || (o.variant == TvVariant::kAuto && any_lwr);
  FitResult r;
  r.velocity_bins = {training.front().velocity_bin_width, training.front().velocity_bins};
  for (int j = 0; j < d.dof; ++j) {
    JointFit jf;
    jf.joint = j;
    jf.lwr = lwr;
    jf.fitted = o.joints.empty() || std::find(o.joints.begin(), o.joints.end(), j) != o.joints.end();
    for (int b = 0; b < kNumBands; ++b) jf.family_fitted[static_cast<std::size_t>(b)] = o.fits_family(band_name(static_cast<Band>(b)));
    const auto wanted = [&](Band b) { return jf.family_fitted[static_cast<std::size_t>(b)]; };
    if (jf.fitted) {
      double q_min = INFINITY, q_max = -INFINITY;
      for (const Series& s : training) {
        for (int k = 0; k < s.rows; ++k) {
          q_min = std::min(q_min, s.at(s.q, k, j));
          q_max = std::max(q_max, s.at(s.q, k, j));
        }
      }
      jf.motion_rad = q_max >= q_min ? q_max - q_min : 0.0;
      jf.held = jf.motion_rad < o.min_motion_rad && o.held_joints == HeldJoints::kDefaultsOnR;
      fit_constant(training, o.margin_for("constant"), o.margin_for("constant_sensor"), jf);
      jf.has_sensor = std::all_of(training.begin(), training.end(), [](const Series& s) { return s.has_r_s; });
      if (jf.held) {
        const JointCalibration& dj = d.joints[static_cast<std::size_t>(j)];
        r.warnings.push_back("joint " + std::to_string(j + 1) + ": held in the training logs (moves only " +
                             warning_number(jf.motion_rad) + " rad < " + warning_number(o.min_motion_rad) +
                             "): its bands on r (constant, time-variant, velocity-based) are not fitted and keep the "
                             "robot's defaults (constant beta " +
                             warning_number(dj.number(detector::families::Constant::kName, "beta").value_or(0)) +
                             " N m); a held joint's r shows none of the link friction it holds once pushed or moved" +
                             (jf.has_sensor ? "; its bands on r_s are fitted" : ""));
      } else {
        fit_time_variant(training, d.joints[static_cast<std::size_t>(j)], o, jf, r.warnings);
      }
      // Replays always carry the bin layout; a series built without one (only the
      // constant and time-variant inputs) has nothing for the velocity-based fit.
      if (training.front().velocity_bins > 0 && (wanted(Band::kVelocity) || wanted(Band::kVelocitySensor))) {
        VelocityFitOptions vo = o.velocity;
        vo.sensor_margin = o.margin_for("velocity_sensor");
        jf.velocity = fit_velocity(training, j, d.joints[static_cast<std::size_t>(j)], vo, o.margin_for("velocity"),
                                   o.min_h_range_Nm, r.warnings);
        if (jf.held || !wanted(Band::kVelocity)) jf.velocity.motor.fitted = false;
        if (!wanted(Band::kVelocitySensor)) jf.velocity.sensor.fitted = false;
      }
      if (wanted(Band::kModelBased)) {
        fit_model_based(training,
                        d.joints[static_cast<std::size_t>(j)].number(detector::families::ModelBased::kName, "constant").value_or(0.0),
                        o.margin_for("model_based"), jf);
      }
    }
    r.joints.push_back(jf);
  }
  return r;
}

Calibration make_calibration(const FitResult& fit, const RobotDefaults& d, double control_period_s,
                             const std::vector<double>& observer_gain, double margin) {
  Calibration c;
  c.robot = d.robot;
  c.control_period_s = control_period_s;
  c.observer_gain = observer_gain;
  c.margin = margin;
  c.notes = fit.warnings;
  for (const JointFit& f : fit.joints) {
    JointCalibration k;
    if (f.fitted) {
      namespace fam = detector::families;
      if (fits_band(f, Band::kConstant)) k.set_number(fam::Constant::kName, "beta", f.beta);  // not on a held joint
      if (fits_band(f, Band::kConstantSensor)) k.set_number(fam::ConstantSensor::kName, "beta", f.beta_s);
      if (fits_band(f, Band::kTimeVariant)) {
        k.set_choice(fam::TimeVariant::kName, "variant", f.lwr);
        k.set_number(fam::TimeVariant::kName, "alpha", f.alpha);
        // Unidentified parameters are left out: the robot's default stays in force.
        if (f.gamma_fitted) k.set_number(fam::TimeVariant::kName, "gamma", f.gamma);
        if (f.theta_fitted) k.set_number(fam::TimeVariant::kName, f.lwr ? "C" : "eps_fr", f.theta);
      }
      if (f.model_based_fitted) k.set_number(fam::ModelBased::kName, "constant", f.model_band_constant);
      const auto velocity = [&](const VelocityFamilyFit& v, const char* family) {
        if (!v.fitted) return;
        if (v.gamma_fitted) k.set_number(family, "gamma", v.gamma);
        k.set_table(family, {v.model_error, v.lower, v.upper});
        c.velocity_bins = fit.velocity_bins;
      };
      velocity(f.velocity.motor, fam::Velocity::kName);
      velocity(f.velocity.sensor, fam::VelocitySensor::kName);
    }
    c.joints.push_back(k);
  }
  return c;
}

bool fits_band(const JointFit& j, Band band) {
  if (!j.fitted || !j.family_fitted[static_cast<std::size_t>(band)]) return false;
  switch (band) {
    case Band::kConstant:
    case Band::kTimeVariant: return !j.held;
    case Band::kVelocity: return j.velocity.motor.fitted;
    case Band::kVelocitySensor: return j.velocity.sensor.fitted;
    case Band::kConstantSensor: return j.has_sensor;
    case Band::kModelBased: return j.model_based_fitted;
  }
  return false;
}

std::vector<std::vector<BandCheck>> check_bands(const Series& s) {
  std::vector<std::vector<BandCheck>> out(static_cast<std::size_t>(s.dof), std::vector<BandCheck>(kNumBands));
  for (int j = 0; j < s.dof; ++j) {
    for (int b = 0; b < kNumBands; ++b) {
      if (!s.has_band(static_cast<Band>(b))) continue;
      const std::vector<double>& x = s.residual(static_cast<Band>(b));
      BandCheck& c = out[static_cast<std::size_t>(j)][static_cast<std::size_t>(b)];
      for (int k = 0; k < s.rows; ++k) {
        const double lo = s.at(s.lower[b], k, j), hi = s.at(s.upper[b], k, j), v = s.at(x, k, j);
        const double half = (hi - lo) / 2, dist = std::fabs(v - (hi + lo) / 2);
        c.peak_ratio = std::max(c.peak_ratio, half > 0 ? dist / half : (dist > 0 ? INFINITY : 0.0));
        if (v > hi || v < lo) ++c.outside;  // the detector's rule: outside when hi < x or x < lo
        ++c.cycles;
      }
    }
  }
  return out;
}

}  // namespace tauguard::calibration
