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
  {
    // A payload at the flange (the detector's Parameters::payload, a property of the run):
    // the columns of the last link's ten rigid-body parameters XX..M (about its frame's
    // origin), so that the detector adds Y pi for the payload's pi without the model being
    // generated again. Row-major n x 10 blocks.
    const int n = robot.dof();
    std::vector<int> columns;
    for (int k = 0; k < kPayloadParameters; ++k) columns.push_back((n - 1) * robot::kParamsPerLink + k);
    const auto flat = [&](const std::vector<std::vector<Ex>>& by_column, std::vector<Ex>& out) {
      for (int i = 0; i < n; ++i) {
        for (int c = 0; c < kPayloadParameters; ++c) out.push_back(by_column[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)]);
      }
    };
    Motion momentum_motion = model.zero_motion(false);  // M(q) qdd with qdd := qd
    for (int i = 0; i < n; ++i) momentum_motion.qdd[static_cast<std::size_t>(i)] = model.inputs().qd[static_cast<std::size_t>(i)];
    std::vector<Ex> observer;
    flat(model.regressor(momentum_motion, columns), observer);
    const std::vector<Ex> ct = model.coriolis_transpose_regressor(columns);
    observer.insert(observer.end(), ct.begin(), ct.end());
    flat(model.regressor(model.zero_motion(true), columns), observer);
    d.functions.push_back({"payload_observer_regressor",
                           "a flange payload's [Y_p; Y_C'; Y_g], row-major n x 10 each: its [p; C' qd; g] = Y pi for pi = "
                           "[XX XY XZ YY YZ ZZ MX MY MZ M] of the payload about the last link's origin",
                           true, false, observer});
    std::vector<Ex> torque;
    flat(model.regressor(model.inputs(), columns), torque);
    d.functions.push_back({"payload_regressor",
                           "a flange payload's Y_tau(q, qd, qdd), row-major n x 10: its tau = Y_tau pi (pi as for "
                           "payload_observer_regressor)",
                           true, true, torque});
  }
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
