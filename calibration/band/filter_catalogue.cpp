#include "tauguard/calibration/band/filter_catalogue.hpp"

#include <stdexcept>

#include "tauguard/firmware/detector/shipped_filters.hpp"

namespace tauguard::calibration::band {

const std::vector<NamedFilter>& shipped_filters() {
#define TAUGUARD_ENTRY(fname, constant, order, cutoff, rate) \
  {#fname, order, cutoff, rate, &::tauguard::generated::filters::constant},
  static const std::vector<NamedFilter> filters = {TAUGUARD_SHIPPED_FILTERS(TAUGUARD_ENTRY)};
#undef TAUGUARD_ENTRY
  return filters;
}

const NamedFilter& filter_named(const std::string& name) {
  std::string known;
  for (const NamedFilter& f : shipped_filters()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw std::invalid_argument("unknown filter '" + name + "' (shipped designs, firmware/generated/filters/: " + known +
                              ")");
}

}  // namespace tauguard::calibration::band
