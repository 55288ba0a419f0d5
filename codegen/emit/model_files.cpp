#include "tauguard/codegen/emit/model_files.hpp"

#include <cstdio>
#include <sstream>

#include "tauguard/codegen/dynamics/closed_form.hpp"
#include "tauguard/codegen/emit/cpp_function.hpp"

namespace tauguard::emit {
namespace {

constexpr const char* kGeneratorVersion = "tauguard-gen 1";

std::string banner(const dynamics::DerivedModel& m, const Provenance& p) {
  std::ostringstream os;
  os << "// GENERATED FILE - DO NOT EDIT.\n"
     << "// Generator: " << kGeneratorVersion << " (codegen/)\n"
     << input_lines(p)
     << "// Regenerate: " << p.command << "\n"
     << "// Robot '" << m.robot.name << "': " << m.robot.dof() << " revolute joints, " << m.robot.convention
     << " kinematics, " << m.base.independent.size() << " base parameters.\n";
  return os.str();
}

std::string base_table(const dynamics::DerivedModel& m) {
  std::ostringstream os;
  const dynamics::ClosedForm cf(m.base, m.robot);
  os << "// Base parameters (theta_b), regrouped from the classical parameters of each link\n"
     << "// (inertia about the link frame origin XX..ZZ, first moments MX..MZ, mass M, rotor IA)"
     << (m.base.closed_form_exact ? ",\n// with the coefficients in closed form in the kinematic lengths:\n"
                                  : ";\n// numeric coefficients (no closed form in the lengths was verified):\n");
  for (std::size_t k = 0; k < cf.size(); ++k) {
    os << "//   " << m.base.names[k] << " = " << cf.text(k) << "\n";
  }
  return os.str();
}

// The description's limits and friction, per joint, for the firmware.
std::string robot_constants(const dynamics::DerivedModel& m, const Provenance& p) {
  const int n = m.robot.dof();
  const std::string src = p.input_label;
  std::ostringstream os;
  os << "// Limits and friction of every joint, from " << src << " (the firmware's compile-time copy).\n";
  auto array = [&](const char* type, const char* name, const std::string& comment, auto value) {
    os << "// " << comment << "; " << src << ".\n";
    os << "inline constexpr " << type << " " << name << "[kDof] = {";
    for (int i = 0; i < n; ++i) os << (i ? ", " : "") << value(m.robot.joints[static_cast<std::size_t>(i)]);
    os << "};\n";
  };
  using J = robot::Joint;
  auto num = [](double v) { return literal(v); };
  array("double", "kPositionMin", "rad, lower position limit (joints[i].limits)", [&](const J& j) { return num(j.limits.position_min); });
  array("double", "kPositionMax", "rad, upper position limit (joints[i].limits)", [&](const J& j) { return num(j.limits.position_max); });
  array("double", "kVelocityLimit", "rad/s, |qd| limit (joints[i].limits)", [&](const J& j) { return num(j.limits.velocity); });
  array("double", "kAccelerationLimit", "rad/s^2, |qdd| limit (joints[i].limits)",
        [&](const J& j) { return num(j.limits.acceleration); });
  array("double", "kTorqueLimit", "N m, |tau| limit (joints[i].limits.torque)", [&](const J& j) { return num(j.limits.torque); });
  // The rotor inertia as the model holds it (its IA column: for an identified model the
  // identified value where IA is a base parameter of its own, 0 where it is regrouped).
  os << "// kg m^2, reflected rotor inertia I_r on M's diagonal (links[i].rotor_inertia): the detector's\n"
     << "// torque-sensor side uses M - I_r (docs/detector.md, \"Rotor inertia\"); " << src << ".\n";
  os << "inline constexpr double kRotorInertia[kDof] = {";
  for (int i = 0; i < n; ++i) os << (i ? ", " : "") << num(m.robot.links[static_cast<std::size_t>(i)].classical()[robot::IA]);
  os << "};\n";
  array("double", "kCoulombPositive", "N m, Coulomb friction for qd > 0 (joints[i].friction.coulomb_pos)",
        [&](const J& j) { return num(j.friction.coulomb_pos); });
  array("double", "kCoulombNegative", "N m, Coulomb friction for qd < 0, <= 0 (joints[i].friction.coulomb_neg)",
        [&](const J& j) { return num(j.friction.coulomb_neg); });
  array("double", "kViscous", "N m s/rad, viscous friction (joints[i].friction.viscous)",
        [&](const J& j) { return num(j.friction.viscous); });
  array("bool", "kHasLuGre", "true where the joint has a LuGre model (joints[i].friction.lugre)",
        [&](const J& j) { return std::string(j.friction.lugre ? "true" : "false"); });
  auto lugre = [&](double robot::LuGre::*field) {
    return [field, &num](const J& j) { return num(j.friction.lugre ? (*j.friction.lugre).*field : 0.0); };
  };
  array("double", "kLuGreSigma0", "N m/rad, LuGre bristle stiffness, 0 without LuGre (friction.lugre.sigma0)",
        lugre(&robot::LuGre::sigma0));
  array("double", "kLuGreSigma1", "N m s/rad, LuGre bristle damping, 0 without LuGre (friction.lugre.sigma1)",
        lugre(&robot::LuGre::sigma1));
  array("double", "kLuGreSigma2", "N m s/rad, LuGre viscous, 0 without LuGre (friction.lugre.sigma2)",
        lugre(&robot::LuGre::sigma2));
  array("double", "kLuGreCoulomb", "N m, LuGre Coulomb level F_c, 0 without LuGre (friction.lugre.coulomb)",
        lugre(&robot::LuGre::coulomb));
  array("double", "kLuGreStiction", "N m, LuGre stiction level F_s, 0 without LuGre (friction.lugre.stiction)",
        lugre(&robot::LuGre::stiction));
  array("double", "kLuGreStribeckVelocity", "rad/s, LuGre Stribeck velocity v_s, 0 without LuGre (friction.lugre.stribeck_velocity)",
        lugre(&robot::LuGre::stribeck_velocity));
  array("bool", "kHasSigmoid", "true where the joint has Gaz et al.'s sigmoid friction tau = phi1 / (1 + exp(-phi2 (qd + phi3))) - "
        "phi1 / (1 + exp(-phi2 phi3)) (joints[i].friction.sigmoid)",
        [&](const J& j) { return std::string(j.friction.sigmoid ? "true" : "false"); });
  auto sigmoid = [&](double robot::Sigmoid::*field) {
    return [field, &num](const J& j) { return num(j.friction.sigmoid ? (*j.friction.sigmoid).*field : 0.0); };
  };
  array("double", "kSigmoidPhi1", "N m, sigmoid span phi1, 0 without a sigmoid (friction.sigmoid.phi1)",
        sigmoid(&robot::Sigmoid::phi1));
  array("double", "kSigmoidPhi2", "s/rad, sigmoid steepness phi2, 0 without a sigmoid (friction.sigmoid.phi2)",
        sigmoid(&robot::Sigmoid::phi2));
  array("double", "kSigmoidPhi3", "rad/s, sigmoid shift phi3 (its centre at qd = -phi3), 0 without a sigmoid (friction.sigmoid.phi3)",
        sigmoid(&robot::Sigmoid::phi3));
  os << "\n";
  return os.str();
}

}  // namespace

std::string regenerate_command(const std::string& input_label, const std::string& band_label,
                               const std::string& out_label, const std::string& parameters_label,
                               const std::string& name) {
  return "tauguard-gen --robot " + input_label + (band_label.empty() ? "" : " --model-band " + band_label) +
         (parameters_label.empty() ? "" : " --parameters " + parameters_label) +
         (name.empty() ? "" : " --name " + name) + " --out " +
         out_label + " (all robots: cmake --build --preset release --target regenerate)";
}

std::string input_lines(const Provenance& p) {
  std::string s = "// Input: " + p.input_label + " (FNV-1a 64: " + p.input_digest + ")\n";
  if (!p.band_label.empty()) s += "// Model band: " + p.band_label + " (FNV-1a 64: " + p.band_digest + ")\n";
  if (!p.parameters_label.empty()) {
    s += "// Identified parameters: " + p.parameters_label + " (FNV-1a 64: " + p.parameters_digest + ")\n";
  }
  return s;
}

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

ModelFiles emit_model_files(const dynamics::DerivedModel& m, const Provenance& p) {
  const int n = m.robot.dof();
  const std::string ns = "tauguard::generated::" + m.robot.name;
  ModelFiles files;
  files.header_name = m.robot.name + "_model.hpp";
  files.source_name = m.robot.name + "_model.cpp";

  std::vector<FunctionSpec> specs;
  for (const auto& f : m.functions) {
    FunctionSpec s;
    s.name = f.name;
    s.takes_qd = f.takes_qd;
    s.takes_qdd = f.takes_qdd;
    s.out_name = "out";
    s.outputs = f.outputs;
    s.doc.push_back(f.summary + ".");
    s.doc.push_back("Operations: " + count_ops(*m.graph, f.outputs).text() + ".");
    specs.push_back(s);
  }

  std::ostringstream h;
  h << banner(m, p) << "//\n" << base_table(m)
    << "//\n// Inputs: q in rad, qd in rad/s, qdd in rad/s^2; outputs in N m, N m s, kg m^2.\n"
    << "#pragma once\n\n#include <cstdint>\n\nnamespace " << ns << " {\n\n"
    << "inline constexpr int kDof = " << n << ";\n"
    << "inline constexpr int kNumBaseParameters = " << m.base.independent.size() << ";\n"
    << "inline constexpr int kNumPieces = " << m.piece_factors.size() << ";  // l = (n^2 + 3n + 2) / 2\n"
    << "inline constexpr int kNumPieceEntries = " << m.piece_entries.size() << ";\n\n";
  h << "// theta_b for the description's parameters (known zeros applied).\n"
    << "inline constexpr double kBaseParameters[kNumBaseParameters] = {\n";
  for (Eigen::Index k = 0; k < m.base.values.size(); ++k) {
    h << "    " << literal(m.base.values(k)) << ",  // " << m.base.names[static_cast<std::size_t>(k)] << "\n";
  }
  h << "};\n\ninline constexpr const char* kBaseParameterNames[kNumBaseParameters] = {";
  for (std::size_t k = 0; k < m.base.names.size(); ++k) h << (k % 8 == 0 ? "\n    " : " ") << '"' << m.base.names[k] << "\",";
  h << "\n};\n\n"
    << "// Q_k of eq. 3.11: kind 0 qdd[i] (that piece is Y_Mi, column i of M), 1 qd[i]*qd[j],\n"
    << "// 2 qd[i]^2, 3 the constant 1 (that piece is Y_g).\n"
    << "struct PieceFactor {\n  std::uint8_t kind, i, j;\n};\n"
    << "inline constexpr PieceFactor kPieceFactors[kNumPieces] = {";
  for (std::size_t k = 0; k < m.piece_factors.size(); ++k) {
    const auto& f = m.piece_factors[k];
    h << (k % 6 == 0 ? "\n    " : " ") << "{" << f.kind << ", " << (f.i < 0 ? 0 : f.i) << ", " << (f.j < 0 ? 0 : f.j)
      << "},";
  }
  h << "\n};\n\n"
    << "// Position of regressor_pieces' output e: entry (row, col) of Y_piece.\n"
    << "struct PieceEntry {\n  std::uint8_t piece, row;\n  std::uint16_t col;\n};\n"
    << "inline constexpr PieceEntry kPieceEntries[kNumPieceEntries] = {";
  for (std::size_t e = 0; e < m.piece_entries.size(); ++e) {
    const auto& pe = m.piece_entries[e];
    h << (e % 6 == 0 ? "\n    " : " ") << "{" << pe.piece << ", " << pe.row << ", " << pe.col << "},";
  }
  h << "\n};\n\n";
  if (!m.band_b_q.empty()) {
    h << "// The bounds folded into model_band (the model band file in the banner): B_Q on the\n"
      << "// estimation error of each Q_k (kPieceFactors' order; the constant 1 is exact) and\n"
      << "// B_theta on the error of each base parameter, in its own unit.\n"
      << "inline constexpr double kModelBandBQ[kNumPieces] = {";
    for (std::size_t k = 0; k < m.band_b_q.size(); ++k) h << (k % 6 == 0 ? "\n    " : " ") << literal(m.band_b_q[k]) << ",";
    h << "\n};\ninline constexpr double kModelBandBTheta[kNumBaseParameters] = {";
    for (std::size_t k = 0; k < m.band_b_theta.size(); ++k) {
      h << (k % 6 == 0 ? "\n    " : " ") << literal(m.band_b_theta[k]) << ",";
    }
    h << "\n};\n";
    const bool bounded = !m.band_cross_term_bound.empty();
    h << "// The cross term sum_p sum_k |Y_kjp(q)| B_Q[k] B_theta[p] of eq. 3.36 is "
      << (bounded ? "replaced in model_band by\n// the constant kModelBandCrossTermBound[j] (N m), its proven upper bound over the declared\n"
                    "// position ranges (interval range analysis, rounded outwards): cross_term: bound.\n"
                  : "evaluated at the state\n// (cross_term: exact).\n")
      << "inline constexpr bool kModelBandCrossTermIsBound = " << (bounded ? "true" : "false") << ";\n";
    if (bounded) {
      h << "inline constexpr double kModelBandCrossTermBound[kDof] = {";
      for (std::size_t k = 0; k < m.band_cross_term_bound.size(); ++k) {
        h << (k ? " " : "") << literal(m.band_cross_term_bound[k]) << ",";
      }
      h << "};\n";
    }
    const bool velocity_bounded = !m.band_velocity_term_bound.empty();
    h << "// The velocity terms sum over k = qd_i qd_j, qd_i^2 of |Y_kj(q) theta_b| B_Q[k] of eq. 3.36 are "
      << (velocity_bounded
              ? "replaced in\n// model_band by the constant kModelBandVelocityTermBound[j] (N m), their proven upper bound over\n"
                "// the declared position ranges (interval range analysis, rounded outwards): velocity_terms: bound.\n"
              : "evaluated\n// at the state (velocity_terms: exact).\n")
      << "inline constexpr bool kModelBandVelocityTermIsBound = " << (velocity_bounded ? "true" : "false") << ";\n";
    if (velocity_bounded) {
      h << "inline constexpr double kModelBandVelocityTermBound[kDof] = {";
      for (std::size_t k = 0; k < m.band_velocity_term_bound.size(); ++k) {
        h << (k ? " " : "") << literal(m.band_velocity_term_bound[k]) << ",";
      }
      h << "};\n";
    }
    h << "\n";
  }
  h << robot_constants(m, p);
  for (const auto& s : specs) {
    for (const auto& line : s.doc) h << "// " << line << "\n";
    h << signature(s, n) << ";\n\n";
  }
  h << "}  // namespace " << ns << "\n";

  std::ostringstream c;
  c << banner(m, p) << "\n#include \"" << files.header_name << "\"\n\n#include <cmath>\n\nnamespace " << ns << " {\n\n";
  for (const auto& s : specs) c << definition(*m.graph, s, n) << "\n";
  c << "}  // namespace " << ns << "\n";

  files.header = h.str();
  files.source = c.str();
  return files;
}

}  // namespace tauguard::emit
