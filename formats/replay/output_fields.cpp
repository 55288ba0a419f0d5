#include "tauguard/formats/replay/output_fields.hpp"

#include <type_traits>

#include "tauguard/firmware/detector/families/all.hpp"

namespace tauguard::replay {
namespace {

struct Flattener {
  std::vector<FieldValue>* values;
  std::size_t offset = 0;
  template <class T>
  void operator()(const char* name, const T& field, int family = -1) {
    const std::string base = family < 0 ? std::string(name) : std::string(name) + "[" + detector::family_name(static_cast<detector::Family>(family)) + "]";
    if constexpr (std::is_array_v<T>) {
      using E = std::remove_cvref_t<decltype(field[0])>;
      for (std::size_t j = 0; j < std::extent_v<T>; ++j) {
        values->push_back({base + "[" + std::to_string(j) + "]", Wire<E>::value(field[j]), offset});
        offset += Wire<E>::kBytes;
      }
    } else {
      values->push_back({base, Wire<T>::value(field), offset});
      offset += Wire<T>::kBytes;
    }
  }
};

}  // namespace

template <int N>
std::vector<FieldValue> flatten(const detector::Output<Arith, N>& out) {
  std::vector<FieldValue> values;
  visit_output(out, Flattener{&values});
  return values;
}

#define TAUGUARD_FLATTEN(n) template std::vector<FieldValue> flatten<n>(const detector::Output<Arith, n>&);
TAUGUARD_JOINT_COUNTS(TAUGUARD_FLATTEN)
#undef TAUGUARD_FLATTEN

}  // namespace tauguard::replay
