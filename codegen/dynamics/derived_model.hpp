// Everything tauguard derives from one robot description, in one expression graph: the
// base parameters and the model functions the emitters print.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tauguard/codegen/dynamics/base_parameters.hpp"
#include "tauguard/codegen/dynamics/regressor_pieces.hpp"
#include "tauguard/codegen/dynamics/symbolic_model.hpp"
#include "tauguard/codegen/expr/graph.hpp"
#include "tauguard/formats/robot/description.hpp"

namespace tauguard::dynamics {

// A payload held at the flange: the last link's rigid-body parameters XX XY XZ YY YZ ZZ MX MY
// MZ M (robot::Param order), the inputs of payload_observer_regressor and payload_regressor.
inline constexpr int kPayloadParameters = 10;

struct ModelFunction {
  std::string name;
  std::string summary;          // one line for comments and reports
  bool takes_qd = false;
  bool takes_qdd = false;
  std::vector<Ex> outputs;
};

struct DerivedModel {
  robot::RobotDescription robot;
  BaseParameterSet base;
  std::unique_ptr<Graph> graph;
  std::vector<ModelFunction> functions;  // momentum, coriolis_transpose_qd, gravity, ...
  // The pieces Y_k as one compact output: nonzero entries only, with their positions.
  struct PieceEntry {
    int piece, row, col;
  };
  std::vector<PieceEntry> piece_entries;
  std::vector<PieceFactor> piece_factors;
  double derivation_seconds = 0;
  // The bounds folded into the function model_band, when it exists (add_model_band):
  // B_Q per component of Q (kPieceFactors' order) and B_theta per base parameter.
  std::vector<double> band_b_q, band_b_theta;
  // With cross_term: bound, the constant per joint that replaced the cross term (its proven
  // upper bound over the declared ranges); empty when the cross term is exact.
  std::vector<double> band_cross_term_bound;
  // With velocity_terms: bound, the constant per joint that replaced the velocity part of the
  // first sum (its proven upper bound); empty when the velocity terms are exact.
  std::vector<double> band_velocity_term_bound;

  const ModelFunction& function(const std::string& name) const;
};

DerivedModel derive(const robot::RobotDescription& robot, const BaseParameterOptions& opt = {});

}  // namespace tauguard::dynamics
