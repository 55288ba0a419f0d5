#include "tauguard/codegen/dynamics/derived_model.hpp"

#include <chrono>
#include <stdexcept>

namespace tauguard::dynamics {

const ModelFunction& DerivedModel::function(const std::string& name) const {
  for (const auto& f : functions) {
    if (f.name == name) return f;
  }
  throw std::out_of_range("no generated function named " + name);
}

DerivedModel derive(const robot::RobotDescription& robot, const BaseParameterOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  DerivedModel d;
  d.robot = robot;
  d.base = find_base_parameters(robot, opt);
  d.graph = std::make_unique<Graph>();
  SymbolicModel model(*d.graph, d.robot);
  d.functions.push_back({"momentum", "generalized momentum p = M(q) qd", true, false, model.momentum()});
  d.functions.push_back({"coriolis_transpose_qd", "C(q, qd)' qd (Christoffel C), the observer's term", true, false,
                         model.coriolis_transpose_qd()});
  d.functions.push_back({"gravity", "gravity torques g(q)", false, false, model.gravity()});
  {
    // What the momentum observer needs every cycle, in one function so that the sines,
    // cosines and link rotations are computed once: [p; C' qd; g].
    std::vector<Ex> terms = d.functions[0].outputs;
    for (int f = 1; f <= 2; ++f) terms.insert(terms.end(), d.functions[static_cast<std::size_t>(f)].outputs.begin(),
                                             d.functions[static_cast<std::size_t>(f)].outputs.end());
    d.functions.push_back({"observer_terms", "[p; C(q, qd)' qd; g(q)] in one pass, for the momentum observer", true,
                           false, terms});
  }
  d.functions.push_back({"mass_matrix", "joint-space inertia M(q), row-major", false, false, model.mass_matrix()});
  d.functions.push_back({"coriolis_matrix", "Christoffel C(q, qd), row-major: M' - 2C is skew", true, false,
                         model.coriolis_matrix()});
  d.functions.push_back({"inverse_dynamics", "tau = M(q) qdd + C(q, qd) qd + g(q), rigid body and rotors", true, true,
                         model.inverse_dynamics()});
  d.functions.push_back({"base_regressor", "base regressor Y_b(q, qd, qdd), row-major n x nb: tau = Y_b theta_b",
                         true, true, base_regressor(model, d.base)});
  d.functions.push_back({"coriolis_transpose_regressor",
                         "Y_C'(q, qd), row-major n x nb: C(q, qd)' qd = Y_C' theta_b", true, false,
                         model.coriolis_transpose_regressor(d.base.independent)});
  const auto pieces = regressor_pieces(model, d.base);
  d.piece_factors = piece_factors(robot.dof());
  const int nb = static_cast<int>(d.base.independent.size());
  std::vector<Ex> compact;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    for (std::size_t e = 0; e < pieces[k].size(); ++e) {
      if (pieces[k][e].is_zero()) continue;
      d.piece_entries.push_back({static_cast<int>(k), static_cast<int>(e) / nb, static_cast<int>(e) % nb});
      compact.push_back(pieces[k][e]);
    }
  }
  d.functions.push_back({"regressor_pieces", "nonzero entries of the Y_k(q) of eq. 3.12, positions in kPieceEntries",
                         false, false, compact});
  d.derivation_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace tauguard::dynamics
