// JointCalibration's accessors: every name checked against the families' descriptions.
#include <stdexcept>

#include "tauguard/firmware/detector/families/all.hpp"
#include "tauguard/formats/calibration/calibration.hpp"

namespace tauguard::calibration {
namespace {

namespace det = ::tauguard::detector;

const det::ParamInfo& parameter(const std::string& family, const std::string& name, det::ParamKind kind) {
  for (const det::FamilyInfo& f : det::kFamilyInfo) {
    if (family != f.name) continue;
    for (int i = 0; i < f.param_count; ++i) {
      const det::ParamInfo& p = f.params[i];
      if (name != p.name) continue;
      const bool number = p.kind == det::ParamKind::kSignal || p.kind == det::ParamKind::kCoef;
      const bool wanted_number = kind == det::ParamKind::kSignal || kind == det::ParamKind::kCoef;
      if (number != wanted_number || (!number && p.kind != kind)) {
        throw std::invalid_argument("calibration: " + family + "." + name + " is not that kind of parameter");
      }
      return p;
    }
    throw std::invalid_argument("calibration: family " + family + " has no parameter '" + name + "'");
  }
  throw std::invalid_argument("calibration: no family '" + family + "'");
}

const det::ParamInfo* table_parameter(const std::string& family) {
  for (const det::FamilyInfo& f : det::kFamilyInfo) {
    if (family != f.name) continue;
    for (int i = 0; i < f.param_count; ++i) {
      if (f.params[i].kind == det::ParamKind::kTable) return &f.params[i];
    }
    throw std::invalid_argument("calibration: family " + family + " has no table");
  }
  throw std::invalid_argument("calibration: no family '" + family + "'");
}

}  // namespace

std::optional<double> JointCalibration::number(const std::string& family, const std::string& name) const {
  parameter(family, name, det::ParamKind::kSignal);
  const auto f = families.find(family);
  if (f == families.end()) return std::nullopt;
  const auto v = f->second.numbers.find(name);
  if (v == f->second.numbers.end()) return std::nullopt;
  return v->second;
}

std::optional<bool> JointCalibration::choice(const std::string& family, const std::string& name) const {
  parameter(family, name, det::ParamKind::kChoice);
  const auto f = families.find(family);
  if (f == families.end()) return std::nullopt;
  const auto v = f->second.choices.find(name);
  if (v == f->second.choices.end()) return std::nullopt;
  return v->second;
}

const FamilyCalibration::Table* JointCalibration::table(const std::string& family) const {
  table_parameter(family);
  const auto f = families.find(family);
  if (f == families.end() || !f->second.table) return nullptr;
  return &*f->second.table;
}

void JointCalibration::set_number(const std::string& family, const std::string& name, double value) {
  parameter(family, name, det::ParamKind::kSignal);
  families[family].numbers[name] = value;
}

void JointCalibration::set_choice(const std::string& family, const std::string& name, bool value) {
  parameter(family, name, det::ParamKind::kChoice);
  families[family].choices[name] = value;
}

void JointCalibration::set_table(const std::string& family, FamilyCalibration::Table t) {
  table_parameter(family);
  families[family].table = std::move(t);
}

bool JointCalibration::has(const std::string& family) const {
  const auto f = families.find(family);
  return f != families.end() && !f->second.empty();
}

}  // namespace tauguard::calibration
