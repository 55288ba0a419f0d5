#include "tauguard/formats/robot/friction_fields.hpp"

namespace tauguard::robot {

Sigmoid read_sigmoid(const formats::Field& f) {
  f.only_keys({"phi1", "phi2", "phi3", "source"});
  Sigmoid s;
  s.phi1 = f["phi1"].number();
  s.phi2 = f["phi2"].number();
  s.phi3 = f["phi3"].number();
  if (const auto problem = sigmoid_problem(s)) f[problem->field].fail(problem->what);
  return s;
}

}  // namespace tauguard::robot
