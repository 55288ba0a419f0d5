#include "tauguard/formats/robot/payload.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "tauguard/formats/common/text.hpp"

namespace tauguard::robot {

detector::Payload detector_payload(const RigidBodyInertia& b) {
  detector::Payload p;
  p.mass = b.mass;
  for (int a = 0; a < 3; ++a) p.com[a] = b.com(a);
  const Eigen::Matrix3d& I = b.inertia_com;
  const double six[6] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
  for (int k = 0; k < 6; ++k) p.inertia_com[k] = six[k];
  return p;
}

namespace {

std::string joined(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + formats::round_trip(v[i]);
  return s;
}

// "key=v1,v2,..." with exactly n numbers.
std::vector<double> numbers_of(const std::string& part, const std::string& key, int n, const std::string& where) {
  const std::string prefix = key + "=";
  if (part.rfind(prefix, 0) != 0) {
    throw std::invalid_argument(where + ": expected '" + prefix + "...', got '" + part + "'");
  }
  std::vector<double> v;
  std::stringstream in(part.substr(prefix.size()));
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw std::invalid_argument(where + ": " + key + ": '" + item + "' is not a number");
    v.push_back(x);
  }
  if (static_cast<int>(v.size()) != n) {
    throw std::invalid_argument(where + ": " + key + ": expected " + std::to_string(n) + " numbers, got " +
                                std::to_string(v.size()));
  }
  return v;
}

}  // namespace

std::string payload_text(const detector::Payload& p) {
  return "mass=" + formats::round_trip(p.mass) + " com=" + joined(p.com, 3) + " inertia_com=" + joined(p.inertia_com, 6);
}

detector::Payload payload_from_text(const std::string& text, const std::string& where) {
  std::stringstream in(text);
  std::vector<std::string> parts;
  for (std::string part; in >> part;) parts.push_back(part);
  if (parts.size() != 3) {
    throw std::invalid_argument(where + ": expected 'mass=... com=x,y,z inertia_com=xx,xy,xz,yy,yz,zz', got '" + text + "'");
  }
  detector::Payload p;
  p.mass = numbers_of(parts[0], "mass", 1, where)[0];
  const auto c = numbers_of(parts[1], "com", 3, where);
  const auto I = numbers_of(parts[2], "inertia_com", 6, where);
  for (int a = 0; a < 3; ++a) p.com[a] = c[static_cast<std::size_t>(a)];
  for (int k = 0; k < 6; ++k) p.inertia_com[k] = I[static_cast<std::size_t>(k)];
  RigidBodyInertia b;
  b.mass = p.mass;
  b.com = {p.com[0], p.com[1], p.com[2]};
  b.inertia_com << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
  if (const auto problem = rigid_body_problem(b)) throw std::invalid_argument(where + ": " + problem->field + ": " + problem->what);
  return p;
}

}  // namespace tauguard::robot
