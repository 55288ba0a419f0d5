// Whether the data can identify the columns asked for, decided on the column-scaled
// regressor (each column of W divided by its norm, so that units do not pass for
// information): a column that is (numerically) zero was never excited; a singular value
// of the scaled W that is tiny relative to the largest is a combination of parameters the
// data cannot see, and its right singular vector names them. An estimate is never
// returned for data that fail this: IdentifiabilityError says which parameters and why.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tauguard::identification {

struct IdentifiabilityOptions {
  double min_relative_singular_value = 1e-7;  // of the scaled W: below it a direction is unidentifiable
  double component_share = 0.1;               // |v_i| above this names parameter i in a weak direction
};

struct WeakDirection {
  double relative_singular_value = 0;  // s_k / s_max of the scaled W
  std::vector<std::pair<std::string, double>> parameters;  // names and components of the singular vector
};

struct Identifiability {
  bool identifiable = true;
  int rank = 0;                           // numerical rank of the scaled W
  double condition_number = 0;            // s_max / s_min of the scaled W (inf when rank deficient)
  std::vector<std::string> unexcited;     // columns that are zero in the data
  std::vector<WeakDirection> weak;        // directions below the threshold
  std::string message() const;            // the diagnosis in words; empty when identifiable
};

class IdentifiabilityError : public std::runtime_error {
 public:
  explicit IdentifiabilityError(Identifiability d) : std::runtime_error(d.message()), diagnosis(std::move(d)) {}
  Identifiability diagnosis;
};

// a: any matrix with a^T a = W^T W for the chosen columns (rows of the triangle R), names
// one per column.
Identifiability check_identifiability(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                                      const IdentifiabilityOptions& options = {});

}  // namespace tauguard::identification
