#include "muscle/muscle_family.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace myospace {

// families/registry.cpp
std::vector<std::unique_ptr<const MuscleFamilyDefinition>> makeBuiltInMuscleFamilies();

namespace {

std::vector<std::unique_ptr<const MuscleFamilyDefinition>>& registry() {
  static std::vector<std::unique_ptr<const MuscleFamilyDefinition>> families = makeBuiltInMuscleFamilies();
  return families;
}

std::string num(double v) { return detail::formatNumber(v); }

}  // namespace

const MuscleFamilyDefinition& registerMuscleFamily(std::unique_ptr<const MuscleFamilyDefinition> family) {
  MYO_DEMAND(family != nullptr, "registerMuscleFamily: no family given");
  MYO_DEMAND(findMuscleFamily(family->family().word()) == nullptr,
             "registerMuscleFamily: a muscle family with this word is already registered");
  if (const char* tag = family->parameterElement()) {
    MYO_DEMAND(std::string(tag) != "path", "registerMuscleFamily: <path> is the muscle's path, not a parameter element");
    for (const std::unique_ptr<const MuscleFamilyDefinition>& f : registry())
      MYO_DEMAND(!f->parameterElement() || std::string(tag) != f->parameterElement(),
                 "registerMuscleFamily: another family already has this parameter element");
  }
  registry().push_back(std::move(family));
  return *registry().back();
}

const MuscleFamilyDefinition* findMuscleFamily(const std::string& word) {
  for (const std::unique_ptr<const MuscleFamilyDefinition>& f : registry())
    if (word == f->family().word()) return f.get();
  return nullptr;
}

const MuscleFamilyDefinition& muscleFamilyDefinition(MuscleFamily family) {
  const MuscleFamilyDefinition* f = findMuscleFamily(family.word());
  MYO_DEMAND(f != nullptr, "muscle family not registered (the Model checks the family word)");
  return *f;
}

std::vector<const MuscleFamilyDefinition*> muscleFamilies() {
  std::vector<const MuscleFamilyDefinition*> out;
  for (const std::unique_ptr<const MuscleFamilyDefinition>& f : registry()) out.push_back(f.get());
  return out;
}

std::string muscleFamilyWords() {
  std::string out;
  for (const std::unique_ptr<const MuscleFamilyDefinition>& f : registry())
    out += (out.empty() ? "" : ", ") + std::string(f->family().word());
  return out;
}

double MuscleFamilyDefinition::maxFiberVelocity(const MuscleParameters& p) const {
  return p.max_contraction_velocity * p.optimal_fiber_length;
}

// ---- ParameterReport: the Model's wording (model/model.cpp's helpers) ----

void ParameterReport::requireFinite(const std::string& field, double v, const char* unit) const {
  if (!std::isfinite(v)) fail(field + " = " + num(v) + unit + ": must be finite");
}

void ParameterReport::requirePositive(const std::string& field, double v, const char* unit) const {
  requireFinite(field, v, unit);
  if (!(v > 0)) fail(field + " = " + num(v) + unit + "; must be > 0");
}

void ParameterReport::requireNonNegative(const std::string& field, double v, const char* unit) const {
  requireFinite(field, v, unit);
  if (!(v >= 0)) fail(field + " = " + num(v) + unit + "; must be >= 0");
}

void ParameterReport::requireInRange(const std::string& field, double v, double lo, double hi,
                                     bool hi_inclusive, const char* unit, const std::string& range_text) const {
  requireFinite(field, v, unit);
  const bool ok = v >= lo && (hi_inclusive ? v <= hi : v < hi);
  if (!ok) fail(field + " = " + num(v) + unit + "; must be in " + range_text);
}

void ParameterReport::requireGreater(const std::string& field, double v, double bound,
                                     const std::string& bound_text) const {
  requireFinite(field, v);
  if (!(v > bound)) fail(field + " = " + num(v) + "; must be > " + bound_text + " = " + num(bound));
}

void ParameterReport::requireUnitInterval(const std::string& field, double v) const {
  requireInRange(field, v, 0.0, 1.0, true, "", "[0, 1]");
}

void ParameterReport::requireOpenUnitInterval(const std::string& field, double v) const {
  requireFinite(field, v);
  if (!(v > 0 && v < 1)) fail(field + " = " + num(v) + "; must be in (0, 1)");
}

}  // namespace myospace
