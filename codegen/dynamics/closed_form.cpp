#include "tauguard/codegen/dynamics/closed_form.hpp"

#include <algorithm>

#include <cmath>
#include <map>
#include <sstream>

#include "tauguard/codegen/emit/cpp_function.hpp"

namespace tauguard::dynamics {

namespace {

std::string number(double v) {
  if (v == std::round(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return emit::literal(v);
}

// "d3^2*d5" for exponents {2, 1}; empty for the constant monomial.
std::string monomial_text(const std::vector<int>& e, const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] == 0) continue;
    if (!s.empty()) s += "*";
    s += names[i] + (e[i] > 1 ? "^" + std::to_string(e[i]) : "");
  }
  return s;
}

// Terms grouped by monomial: "XX2 - YY2 + YY3 + 2*d3*MZ3 + d3^2*(M3 + M4 + M5 + M6 + M7)".
std::string format(const std::vector<ClosedFormTerm>& terms, bool exact, const robot::RobotDescription& robot) {
  std::vector<std::string> length_names;
  for (const auto& l : robot.lengths) length_names.push_back(l.name);
  // Key: (degree, exponents) so that lower powers come first.
  std::map<std::pair<int, std::vector<int>>, std::vector<std::pair<double, int>>> groups;
  for (const auto& t : terms) {
    if (!exact || t.monomials.empty()) {
      groups[{0, {}}].push_back({t.coefficient, t.classical});
      continue;
    }
    for (const auto& [c, e] : t.monomials) {
      int deg = 0;
      for (int x : e) deg += x;
      groups[{deg, e}].push_back({c, t.classical});
    }
  }
  std::string out;
  auto append = [&out](double sign_source, const std::string& body) {
    if (out.empty()) {
      out = (sign_source < 0 ? "-" : "") + body;
    } else {
      out += (sign_source < 0 ? " - " : " + ") + body;
    }
  };
  for (auto& [key, members] : groups) {
    std::sort(members.begin(), members.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const std::string mono = monomial_text(key.second, length_names);
    auto product = [&](double c, int param) {
      const double a = std::abs(c);
      std::string s = a == 1.0 ? "" : number(a) + "*";
      return s + robot.parameter_label(param);
    };
    if (mono.empty() || members.size() == 1) {
      for (const auto& [c, param] : members) {
        std::string p = product(c, param);
        if (!mono.empty()) {
          const double a = std::abs(c);
          p = (a == 1.0 ? "" : number(a) + "*") + mono + "*" + robot.parameter_label(param);
        }
        append(c, p);
      }
      continue;
    }
    // Factor out the sign when every member shares it, as in -d5*(M5 + M6 + M7).
    const bool all_negative = std::all_of(members.begin(), members.end(), [](const auto& m) { return m.first < 0; });
    std::string inner;
    for (const auto& [c, param] : members) {
      const double sc = all_negative ? -c : c;
      const std::string p = product(sc, param);
      inner += inner.empty() ? (sc < 0 ? "-" + p : p) : (sc < 0 ? " - " : " + ") + p;
    }
    append(all_negative ? -1.0 : 1.0, mono + "*(" + inner + ")");
  }
  return out.empty() ? "0" : out;
}

}  // namespace

ClosedForm::ClosedForm(const BaseParameterSet& set, const robot::RobotDescription& robot) {
  for (const auto& l : robot.lengths) {
    lengths_.emplace_back(l.name);
    length_values_.push_back(robot.length(l));
  }
  auto param = [&](int c) -> const GiNaC::symbol& {
    auto it = params_.find(c);
    if (it == params_.end()) it = params_.emplace(c, GiNaC::symbol(robot.parameter_label(c))).first;
    return it->second;
  };
  for (const auto& terms : set.terms) {
    GiNaC::ex f = 0;
    for (const auto& t : terms) {
      GiNaC::ex c = 0;
      if (t.monomials.empty() || !set.closed_form_exact) {
        c = t.coefficient;
      } else {
        for (const auto& [value, exps] : t.monomials) {
          // Integer coefficients stay exact; others (non-right-angle twists) stay decimal.
          GiNaC::ex m = value == std::round(value) ? GiNaC::ex(GiNaC::numeric(static_cast<long>(value)))
                                                   : GiNaC::ex(GiNaC::numeric(value));
          for (std::size_t i = 0; i < exps.size(); ++i) m *= GiNaC::pow(lengths_[i], exps[i]);
          c += m;
        }
      }
      f += c * param(t.classical);
    }
    // Grouped by powers of the lengths, as in the thesis's Table 2.6: d3^2*(M3+...+M7)+...
    GiNaC::lst ls;
    for (const auto& l : lengths_) ls.append(l);
    formulas_.push_back(lengths_.empty() ? f.expand() : GiNaC::collect(f.expand(), ls, true));
  }
  for (const auto& terms : set.terms) texts_.push_back(format(terms, set.closed_form_exact, robot));
}

std::string ClosedForm::text(std::size_t k) const { return texts_[k]; }


double ClosedForm::evaluate(std::size_t k, const Eigen::VectorXd& classical) const {
  GiNaC::exmap values;
  for (const auto& [c, s] : params_) values[s] = classical(c);
  for (std::size_t i = 0; i < lengths_.size(); ++i) values[lengths_[i]] = length_values_[i];
  const GiNaC::ex v = GiNaC::evalf(formulas_[k].subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("closed form did not evaluate to a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace tauguard::dynamics
