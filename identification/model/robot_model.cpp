#include "tauguard/identification/model/robot_model.hpp"

#include <stdexcept>

#include "tauguard_robots.hpp"

namespace tauguard::identification {

namespace {

// Adapters from pointers to the generated functions' fixed-size array references: the
// generated code takes double (&)[N] so that a wrong size cannot compile; here the sizes
// come from the same namespace's constants.
template <int N>
const double (&as_array(const double* p))[N] {
  return *reinterpret_cast<const double(*)[N]>(p);
}
template <int N>
double (&as_array(double* p))[N] {
  return *reinterpret_cast<double(*)[N]>(p);
}

template <class T>
std::vector<T> to_vector(const T* p, int n) {
  return std::vector<T>(p, p + n);
}

#define TAUGUARD_BIND_ROBOT(ns)                                                                          \
  RobotModel bind_##ns() {                                                                               \
    namespace g = ::tauguard::generated::ns;                                                             \
    constexpr int n = g::kDof;                                                                           \
    constexpr int nb = g::kNumBaseParameters;                                                            \
    RobotModel m;                                                                                        \
    m.name = #ns;                                                                                        \
    m.dof = n;                                                                                           \
    m.base_parameters = nb;                                                                              \
    for (int i = 0; i < nb; ++i) m.base_names.emplace_back(g::kBaseParameterNames[i]);                  \
    m.base_values = to_vector(g::kBaseParameters, nb);                                                   \
    m.position_min = to_vector(g::kPositionMin, n);                                                      \
    m.position_max = to_vector(g::kPositionMax, n);                                                      \
    m.velocity_limit = to_vector(g::kVelocityLimit, n);                                                  \
    m.acceleration_limit = to_vector(g::kAccelerationLimit, n);                                          \
    m.torque_limit = to_vector(g::kTorqueLimit, n);                                                      \
    m.coulomb_positive = to_vector(g::kCoulombPositive, n);                                              \
    m.coulomb_negative = to_vector(g::kCoulombNegative, n);                                              \
    m.viscous = to_vector(g::kViscous, n);                                                               \
    m.base_regressor = [](const double* q, const double* qd, const double* qdd, double* out) {          \
      g::base_regressor(as_array<n>(q), as_array<n>(qd), as_array<n>(qdd), as_array<n * nb>(out));      \
    };                                                                                                   \
    m.mass_matrix = [](const double* q, double* out) { g::mass_matrix(as_array<n>(q), as_array<n * n>(out)); }; \
    m.gravity = [](const double* q, double* out) { g::gravity(as_array<n>(q), as_array<n>(out)); };     \
    m.inverse_dynamics = [](const double* q, const double* qd, const double* qdd, double* out) {        \
      g::inverse_dynamics(as_array<n>(q), as_array<n>(qd), as_array<n>(qdd), as_array<n>(out));         \
    };                                                                                                   \
    return m;                                                                                            \
  }

TAUGUARD_ROBOTS(TAUGUARD_BIND_ROBOT)  // every robot of the build's registry
#undef TAUGUARD_BIND_ROBOT

}  // namespace

std::string identification_robots() { return ::tauguard::detector::kRobotNames; }

const RobotModel& robot_model(const std::string& name) {
#define TAUGUARD_FIND_ROBOT(ns)                  \
  if (name == #ns) {                             \
    static const RobotModel model = bind_##ns(); \
    return model;                                \
  }
  TAUGUARD_ROBOTS(TAUGUARD_FIND_ROBOT)
#undef TAUGUARD_FIND_ROBOT
  throw std::invalid_argument("robot '" + name + "' has no identification model (known: " + identification_robots() + ")");
}

}  // namespace tauguard::identification
