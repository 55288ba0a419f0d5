#include "tauguard/codegen/emit/fixed_model_files.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "tauguard/codegen/emit/cpp_function.hpp"
#include "tauguard/codegen/emit/fixed_function.hpp"

namespace tauguard::emit {

std::vector<fixed::Interval> declared_input_ranges(const robot::RobotDescription& r) {
  const int n = r.dof();
  std::vector<fixed::Interval> v(static_cast<std::size_t>(3 * n));
  for (int i = 0; i < n; ++i) {
    const auto& l = r.joints[static_cast<std::size_t>(i)].limits;
    v[static_cast<std::size_t>(i)] = {l.position_min, l.position_max};
    v[static_cast<std::size_t>(n + i)] = {-l.velocity, l.velocity};
    v[static_cast<std::size_t>(2 * n + i)] = {-l.acceleration, l.acceleration};
  }
  return v;
}

std::map<int, fixed::Interval> fixed_input_ranges(const robot::RobotDescription& r) {
  const int n = r.dof();
  const auto declared = declared_input_ranges(r);
  std::map<int, fixed::Interval> m;
  for (int v = 0; v < 3 * n; ++v) {
    const auto d = declared[static_cast<std::size_t>(v)];
    const int frac = v < n ? fixed::kAngleFrac : fixed::frac_for(d.magnitude());
    const double half = std::ldexp(1.0, -(frac + 1));
    m[v] = {d.lo - half, d.hi + half};
  }
  return m;
}

namespace {

// The generated functions the detector calls (firmware/detector/model_binding.hpp): they go
// to <robot>_model_fx.cpp, the one file a firmware image compiles; the rest to _aux.cpp.
constexpr const char* kDetectorFunctions[] = {"observer_terms", "observer_and_model_terms", "payload_observer_regressor",
                                              "payload_regressor"};
constexpr const char* kDetectorFunctionList =
    "observer_terms_fx, observer_and_model_terms_fx, payload_observer_regressor_fx, payload_regressor_fx";

bool is_detector_function(const std::string& name) {
  for (const char* d : kDetectorFunctions) {
    if (name == d) return true;
  }
  return false;
}

// Shortest text that reads back to exactly v: a printed bound is the proven bound.
std::string g17(double v) { return literal(v); }

}  // namespace

FixedModelFiles emit_fixed_model_files(const dynamics::DerivedModel& m, const Provenance& prov) {
  const int n = m.robot.dof();
  const std::string base = m.robot.name + "_model_fx";
  const std::string ns = "tauguard::generated::" + m.robot.name;
  const auto inputs = fixed_input_ranges(m.robot);
  const auto declared = declared_input_ranges(m.robot);
  std::map<int, int> input_frac;  // qd and qdd, from their declared ranges
  for (int v = n; v < 3 * n; ++v) input_frac[v] = fixed::frac_for(declared[static_cast<std::size_t>(v)].magnitude());
  FixedModelFiles out;

  std::ostringstream banner;
  banner << "// GENERATED FILE - DO NOT EDIT.\n"
         << "// Generator: tauguard-gen 1 (codegen/), fixed-point emission\n"
         << input_lines(prov)
         << "// Regenerate: " << prov.command << "\n";

  std::ostringstream h, c, aux, b, j;
  h << banner.str() << "//\n// Integer-only model functions of robot '" << m.robot.name
    << "': int32 values in the Q formats below, int64\n// products, every store truncated (floor; firmware/fixed/q_format.hpp). Inputs outside their declared\n"
       "// ranges are clamped and raise st.saturated; no value computed from clamped inputs can\n"
       "// leave its format (the plan's proof), so the operations after them do not saturate.\n"
    << "#pragma once\n\n#include <cstdint>\n\n#include \"fixed/q_format.hpp\"\n\nnamespace " << ns << " {\n\n"
    << "// Input formats: joint angles in Q" << fixed::kAngleFrac << " rad; qd[i] in Q(kQdFrac[i]) rad/s; qdd[i] in "
    << "Q(kQddFrac[i]) rad/s^2.\n"
    << "inline constexpr int kAngleFrac = " << fixed::kAngleFrac << ";\n";
  auto frac_array = [&](const char* name, int first) {
    h << "inline constexpr std::int8_t " << name << "[" << n << "] = {";
    for (int i = 0; i < n; ++i) {
      h << (i ? ", " : "") << fixed::frac_for(declared[static_cast<std::size_t>(first + i)].magnitude());
    }
    h << "};\n";
  };
  frac_array("kQdFrac", n);
  frac_array("kQddFrac", 2 * n);
  h << "\n";

  c << banner.str() << "//\n// The functions the detector calls every cycle: " << kDetectorFunctionList
    << ".\n// A firmware image compiles this file only; the others are in " << base << "_aux.cpp.\n"
    << "\n#include \"" << base << ".hpp\"\n\n#include \"fixed/trig.hpp\"\n\nnamespace " << ns << " {\n\n";
  aux << banner.str() << "//\n// The functions the detector does not call (separate observer terms, mass matrix,\n"
      << "// regressors), for tests and host tools; integer-only like the others.\n"
      << "\n#include \"" << base << ".hpp\"\n\n#include \"fixed/trig.hpp\"\n\nnamespace " << ns << " {\n\n";
  b << banner.str() << "//\n// HOST-ONLY: proven output ranges and error bounds of the fixed-point functions, for\n"
    << "// tests and tools (floating-point constants; not part of the firmware build).\n#pragma once\n\nnamespace "
    << ns << "::fx_bounds {\n\n";
  j << "{\n  \"robot\": \"" << m.robot.name << "\",\n  \"input\": \"" << prov.input_label << "\",\n";
  if (!prov.band_label.empty()) j << "  \"model_band_input\": \"" << prov.band_label << "\",\n";
  if (!prov.parameters_label.empty()) j << "  \"parameters_input\": \"" << prov.parameters_label << "\",\n";
  j << "  \"angle_frac\": " << fixed::kAngleFrac << ",\n  \"sincos_error_bound\": " << fixed::kSinCosError
    << ",\n  \"functions\": [\n";

  bool first_fn = true;
  for (const auto& f : m.functions) {
    // The Christoffel matrix serves tests and tools on the host; the detector needs
    // C' qd (and its regressor), so it has no fixed-point twin.
    if (f.name == "coriolis_matrix") continue;
    const fixed::FixedPlan plan = fixed::plan_fixed(*m.graph, f.outputs, inputs, input_frac);
    FixedFunctionSpec spec{f.name + "_fx", f.takes_qd, f.takes_qdd, f.outputs};
    FixedOpCount ops;
    const std::string def = fixed_definition(*m.graph, plan, spec, n, declared, ops);
    FixedFunctionReport rep;
    rep.name = spec.name;
    rep.ops = ops.text();
    rep.total_ops = ops.total();
    for (const auto& o : f.outputs) {
      const auto& p = plan.nodes[static_cast<std::size_t>(o.id())];
      FixedOutputReport r{p.range, o.is_zero() ? 0 : p.frac, p.error};
      rep.worst_bound = std::max(rep.worst_bound, p.error);
      rep.outputs.push_back(r);
    }
    double max_range = 0;
    for (const auto& o : rep.outputs) max_range = std::max(max_range, o.range.magnitude());
    // Header: formats of the outputs and the declaration with its proven bound.
    std::string upper;
    for (char ch : f.name) upper += ch == '_' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    h << "// " << f.summary << ".\n// Operations: " << ops.text() << "; int64 products.\n"
      << "// Proven: outputs within +-" << g17(max_range) << ", |error| <= " << g17(rep.worst_bound)
      << " on every output (per output: " << base << "_report.json).\n"
      << "inline constexpr std::int8_t k_" << f.name << "_frac[" << f.outputs.size() << "] = {";
    for (std::size_t k = 0; k < rep.outputs.size(); ++k) h << (k % 16 == 0 ? "\n    " : " ") << rep.outputs[k].frac << ",";
    h << "\n};\n" << fixed_signature(spec, n) << ";\n\n";
    (is_detector_function(f.name) ? c : aux) << def << "\n";
    b << "inline constexpr double k_" << f.name << "_bound[" << f.outputs.size() << "] = {";
    for (std::size_t k = 0; k < rep.outputs.size(); ++k) b << (k % 6 == 0 ? "\n    " : " ") << literal(rep.outputs[k].bound) << ",";
    b << "\n};\n";
    j << (first_fn ? "" : ",\n") << "    {\"name\": \"" << spec.name << "\", \"operations\": \"" << ops.text()
      << "\", \"widest_word\": \"int64\", \"worst_bound\": " << g17(rep.worst_bound) << ",\n      \"outputs\": [";
    for (std::size_t k = 0; k < rep.outputs.size(); ++k) {
      const auto& r = rep.outputs[k];
      j << (k ? ",\n        " : "\n        ") << "{\"range\": [" << g17(r.range.lo) << ", " << g17(r.range.hi)
        << "], \"frac\": " << r.frac << ", \"bound\": " << g17(r.bound) << "}";
    }
    j << "]}";
    first_fn = false;
    out.reports.push_back(rep);
  }
  // Regressor-times-parameter products: |sum_j (Y_ij + e_ij) theta_j - sum_j Y_ij theta_j|
  // <= sum_j e_ij |theta_j| (theta_b exact; rounding the product is the caller's store).
  auto products = [&](const std::string& fname) {
    std::vector<double> bound(static_cast<std::size_t>(n), 0.0);
    for (const auto& rep : out.reports) {
      if (rep.name != fname + "_fx") continue;
      const std::size_t nb = m.base.independent.size();
      for (int i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < nb; ++k) {
          bound[static_cast<std::size_t>(i)] +=
              rep.outputs[static_cast<std::size_t>(i) * nb + k].bound * std::abs(m.base.values(static_cast<Eigen::Index>(k)));
        }
      }
    }
    return bound;
  };
  out.regressor_product_bound = products("base_regressor");
  out.coriolis_regressor_product_bound = products("coriolis_transpose_regressor");
  j << "\n  ],\n  \"base_regressor_times_theta_b_bound\": [";
  for (int i = 0; i < n; ++i) j << (i ? ", " : "") << g17(out.regressor_product_bound[static_cast<std::size_t>(i)]);
  j << "],\n  \"coriolis_transpose_regressor_times_theta_b_bound\": [";
  for (int i = 0; i < n; ++i) j << (i ? ", " : "") << g17(out.coriolis_regressor_product_bound[static_cast<std::size_t>(i)]);
  j << "]\n}\n";
  h << "}  // namespace " << ns << "\n";
  c << "}  // namespace " << ns << "\n";
  aux << "}  // namespace " << ns << "\n";
  b << "}  // namespace " << ns << "::fx_bounds\n";
  out.files = {{base + ".hpp", h.str()}, {base + ".cpp", c.str()}, {base + "_aux.cpp", aux.str()},
               {base + "_bounds.hpp", b.str()}, {base + "_report.json", j.str()}};
  return out;
}

}  // namespace tauguard::emit
