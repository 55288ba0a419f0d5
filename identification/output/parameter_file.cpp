#include "tauguard/identification/output/parameter_file.hpp"

#include <cmath>
#include <stdexcept>

namespace tauguard::identification {

double parameter_bound(const EliminationResult& r, int column, double sigmas) {
  if (r.significant[static_cast<std::size_t>(column)]) return sigmas * r.final_standard_error[column];
  const LeastSquaresFit& first = r.iterations.front();
  for (std::size_t i = 0; i < first.columns.size(); ++i) {
    if (first.columns[i] == column) {
      const auto e = static_cast<Eigen::Index>(i);
      return std::abs(first.estimate[e]) + sigmas * first.standard_error[e];
    }
  }
  return 0.0;
}

namespace {

robot::IdentifiedParameter entry(const EliminationResult& r, int c, double sigmas) {
  robot::IdentifiedParameter p;
  p.value = r.final_estimate[c];
  p.standard_error = r.final_standard_error[c];
  p.bound = parameter_bound(r, c, sigmas);
  p.significant = static_cast<bool>(r.significant[static_cast<std::size_t>(c)]);
  return p;
}

}  // namespace

robot::IdentifiedParameters identified_parameters(const ParameterFileInput& in) {
  if (!in.layout || !in.result || in.result->iterations.empty()) throw std::invalid_argument("parameter file: no result");
  const ColumnLayout& l = *in.layout;
  const EliminationResult& r = *in.result;
  const LeastSquaresFit& last = r.iterations.back();
  robot::IdentifiedParameters p;
  p.robot = in.robot;
  p.sources = in.sources;
  p.torque = in.torque_source;
  p.fit.method = in.eliminated ? "relative_weight_elimination" : "least_squares";
  p.fit.equations = last.rows;
  p.fit.iterations = static_cast<int>(r.iterations.size());
  p.fit.t_threshold = in.elimination.t_threshold;
  p.fit.weight_threshold_percent = in.elimination.weight_threshold_percent;
  p.fit.residual_sigma = std::sqrt(last.residual_variance);
  p.fit.r_squared = last.weights.r_squared;
  p.fit.condition_number = last.identifiability.condition_number;
  p.fit.confidence_sigmas = in.confidence_sigmas;
  for (int c = 0; c < l.base; ++c) {
    p.base.push_back(entry(r, c, in.confidence_sigmas));
    p.base.back().name = l.names[static_cast<std::size_t>(c)];
  }
  if (l.friction.coulomb || l.friction.viscous) {
    p.friction.resize(static_cast<std::size_t>(l.dof));
    for (int j = 0; j < l.dof; ++j) {
      robot::IdentifiedFriction& f = p.friction[static_cast<std::size_t>(j)];
      if (l.coulomb_positive_column(j) >= 0) f.coulomb_positive = entry(r, l.coulomb_positive_column(j), in.confidence_sigmas);
      if (l.coulomb_negative_column(j) >= 0) f.coulomb_negative = entry(r, l.coulomb_negative_column(j), in.confidence_sigmas);
      if (l.viscous_column(j) >= 0) f.viscous = entry(r, l.viscous_column(j), in.confidence_sigmas);
    }
  }
  if (l.elasticity) {
    for (int j = 0; j < l.dof; ++j) p.elasticity.push_back(entry(r, l.elasticity_column(j), in.confidence_sigmas));
  }
  return p;
}

std::string parameter_file_text(const ParameterFileInput& in) { return robot::identified_parameters_yaml(identified_parameters(in)); }

void write_parameter_file(const std::string& path, const ParameterFileInput& in) {
  robot::save_identified_parameters(path, identified_parameters(in));
}

}  // namespace tauguard::identification
