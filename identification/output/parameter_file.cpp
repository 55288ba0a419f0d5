#include "output/parameter_file.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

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

void value_entry(YAML::Emitter& y, const EliminationResult& r, int c, double sigmas) {
  y << YAML::Key << "value" << YAML::Value << r.final_estimate[c];
  y << YAML::Key << "standard_error" << YAML::Value << r.final_standard_error[c];
  y << YAML::Key << "bound" << YAML::Value << parameter_bound(r, c, sigmas);
  y << YAML::Key << "significant" << YAML::Value << static_cast<bool>(r.significant[static_cast<std::size_t>(c)]);
}

}  // namespace

std::string parameter_file_text(const ParameterFileInput& in) {
  if (!in.layout || !in.result || in.result->iterations.empty()) throw std::invalid_argument("parameter file: no result");
  const ColumnLayout& l = *in.layout;
  const EliminationResult& r = *in.result;
  const LeastSquaresFit& last = r.iterations.back();
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "tauguard-identification-1";
  y << YAML::Key << "robot" << YAML::Value << in.robot;
  y << YAML::Key << "sources" << YAML::Value << YAML::Flow << in.sources;
  y << YAML::Key << "torque" << YAML::Value << in.torque_source;
  y << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "method" << YAML::Value << (in.eliminated ? "relative_weight_elimination" : "least_squares");
  y << YAML::Key << "equations" << YAML::Value << last.rows;
  y << YAML::Key << "iterations" << YAML::Value << static_cast<int>(r.iterations.size());
  y << YAML::Key << "t_threshold" << YAML::Value << in.elimination.t_threshold;
  y << YAML::Key << "weight_threshold_percent" << YAML::Value << in.elimination.weight_threshold_percent;
  y << YAML::Key << "residual_sigma" << YAML::Value << std::sqrt(last.residual_variance);
  y << YAML::Key << "r_squared" << YAML::Value << last.weights.r_squared;
  y << YAML::Key << "condition_number" << YAML::Value << last.identifiability.condition_number;
  y << YAML::Key << "confidence_sigmas" << YAML::Value << in.confidence_sigmas;
  y << YAML::EndMap;
  y << YAML::Key << "base_parameters" << YAML::Value << YAML::BeginSeq;
  for (int c = 0; c < l.base; ++c) {
    y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << l.names[static_cast<std::size_t>(c)];
    value_entry(y, r, c, in.confidence_sigmas);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "friction" << YAML::Value << YAML::BeginSeq;
  if (l.friction.coulomb || l.friction.viscous) {
    for (int j = 0; j < l.dof; ++j) {
      y << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << j + 1;
      const std::pair<const char*, int> kinds[] = {{"coulomb_positive", l.coulomb_positive_column(j)},
                                                   {"coulomb_negative", l.coulomb_negative_column(j)},
                                                   {"viscous", l.viscous_column(j)}};
      for (const auto& [key, c] : kinds) {
        if (c < 0) continue;
        y << YAML::Key << key << YAML::Value << YAML::BeginMap;
        value_entry(y, r, c, in.confidence_sigmas);
        y << YAML::EndMap;
      }
      y << YAML::EndMap;
    }
  }
  y << YAML::EndSeq;
  if (l.elasticity) {
    // Eq. 2.12's D_j / K_j in s: the joint's damping over its stiffness.
    y << YAML::Key << "elasticity" << YAML::Value << YAML::BeginSeq;
    for (int j = 0; j < l.dof; ++j) {
      y << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << j + 1;
      y << YAML::Key << "damping_over_stiffness" << YAML::Value << YAML::BeginMap;
      value_entry(y, r, l.elasticity_column(j), in.confidence_sigmas);
      y << YAML::EndMap << YAML::EndMap;
    }
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

void write_parameter_file(const std::string& path, const ParameterFileInput& in) {
  const std::string text = parameter_file_text(in);
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the parameter file");
  out << text;
  if (!out) throw std::runtime_error(path + ": writing the parameter file failed");
}

}  // namespace tauguard::identification
