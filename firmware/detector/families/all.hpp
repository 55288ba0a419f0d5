// Every threshold family, in the order files and tables list them, and the visitors that
// derive everything else from their descriptions (family.hpp says what one declares).
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "detector/families/constant.hpp"
#include "detector/families/constant_sensor.hpp"
#include "detector/families/model_based.hpp"
#include "detector/families/time_variant.hpp"
#include "detector/families/velocity.hpp"
#include "detector/families/velocity_sensor.hpp"

namespace tauguard::detector {

template <int Id, class... F>
struct FindFamily {
  using type = void;
};
template <int Id, class First, class... Rest>
struct FindFamily<Id, First, Rest...> {
  using type = std::conditional_t<static_cast<int>(First::kId) == Id, First, typename FindFamily<Id, Rest...>::type>;
};

// The visitors below and the detector's lambdas over them are always inlined: the step's
// band evaluation compiles to the straight loops it would be written as by hand (a call per
// family would cost the Cortex-M's budget, docs/mcu.md).
#define TAUGUARD_INLINE __attribute__((always_inline))

template <class... F>
struct FamilyList {
  static constexpr int kCount = sizeof...(F);
  // The family whose Family value is Id.
  template <int Id>
  using by_id = typename FindFamily<Id, F...>::type;
  // v.template operator()<F>() for every family, in order.
  template <class V>
  TAUGUARD_INLINE static constexpr void for_each(V&& v) {
    (v.template operator()<F>(), ...);
  }
};

// The list; adding a family is one entry here. The order is the one of the calibration
// file's sections and of the fit tables; Family's values (the bits) are independent of it.
using AllFamilies = FamilyList<families::Constant, families::ConstantSensor, families::TimeVariant, families::ModelBased,
                               families::Velocity, families::VelocitySensor>;
static_assert(AllFamilies::kCount == kNumFamilies, "every Family value has its file, and only one");

template <class V>
TAUGUARD_INLINE constexpr void for_each_family(V&& v) {
  AllFamilies::for_each(static_cast<V&&>(v));
}

template <int Id>
using FamilyById = AllFamilies::by_id<Id>;

// The first Family value after `id` whose family is counted in another probe stage.
constexpr int stage_group_end(int id) {
  int end = id + 1;
  while (end < kNumFamilies && [&] {
    Stage a{}, b{};
    for_each_family([&]<class F>() {
      if (static_cast<int>(F::kId) == id) a = F::kStage;
      if (static_cast<int>(F::kId) == end) b = F::kStage;
    });
    return a == b;
  }()) {
    ++end;
  }
  return end;
}

// v.template operator()<F...>() once per probe stage, with the families counted in it, in
// the order of their Family values (the detector's bits and its stages follow that order;
// a stage's families are adjacent): the detector evaluates one stage's families in one pass
// over the joints.
template <int Begin = 0, class V>
TAUGUARD_INLINE constexpr void for_each_stage_group(V&& v) {
  if constexpr (Begin < kNumFamilies) {
    constexpr int end = stage_group_end(Begin);
    [&]<int... I>(std::integer_sequence<int, I...>) TAUGUARD_INLINE {
      v.template operator()<FamilyById<Begin + I>...>();
    }(std::make_integer_sequence<int, end - Begin>{});
    for_each_stage_group<end>(v);
  }
}

// f(std::integral_constant<std::size_t, I>) for I = 0 .. F's parameter count - 1, so that a
// visitor can take F::kParams[I].kind as a constant (the members differ in type).
template <class F, class V>
constexpr void for_each_parameter_index(V&& v) {
  constexpr std::size_t n = sizeof(F::kParams) / sizeof(F::kParams[0]);
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (v(std::integral_constant<std::size_t, I>{}), ...);
  }(std::make_index_sequence<n>{});
}

// The families as data, in AllFamilies' order, for code that walks them at run time (the
// calibration file, scene keys, tables): what each descriptor says, without its members.
struct FamilyInfo {
  Family id;
  const char* name;
  const char* cpp_name;
  Residual residual;
  const ParamInfo* params;
  int param_count;
};
struct FamilyInfoTable {
  FamilyInfo family[kNumFamilies];
  constexpr const FamilyInfo* begin() const { return family; }
  constexpr const FamilyInfo* end() const { return family + kNumFamilies; }
  // The family with this Family value (the table is in the list's order, not the values').
  constexpr const FamilyInfo& of(Family id) const {
    for (const FamilyInfo& f : family) {
      if (f.id == id) return f;
    }
    return family[0];  // not reached: every Family value has its entry (static_assert above)
  }
};
inline constexpr FamilyInfoTable kFamilyInfo = [] {
  FamilyInfoTable t{};
  int i = 0;
  for_each_family([&]<class F>() {
    t.family[i++] = {F::kId, F::kName, F::kCppName, F::kResidual, F::kParams,
                     static_cast<int>(sizeof(F::kParams) / sizeof(F::kParams[0]))};
  });
  return t;
}();

constexpr const char* family_name(Family f) {
  const char* name = "";
  for_each_family([&]<class F>() {
    if (F::kId == f) name = F::kName;
  });
  return name;
}

constexpr Residual family_residual(Family f) {
  Residual r = Residual::kMotor;
  for_each_family([&]<class F>() {
    if (F::kId == f) r = F::kResidual;
  });
  return r;
}

// -1 when no family has that name.
constexpr int family_index(const char* name) {
  int index = -1;
  for_each_family([&]<class F>() {
    const char* a = F::kName;
    const char* b = name;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == '\0' && *b == '\0') index = static_cast<int>(F::kId);
  });
  return index;
}

}  // namespace tauguard::detector
