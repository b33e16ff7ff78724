#pragma once
/// @file number_fields.h
/// Helper for families whose parameter element is a plain struct of numbers: one table
/// {attribute, member} read, written back (the values that differ from the defaults) and
/// listed from the same place. Internal to lib/muscle/families.

#include <string>
#include <vector>

#include "muscle/muscle_family.h"

namespace myospace::families {

template <typename Struct>
struct NumberField {
  const char* attribute;
  double Struct::*member;
};

template <typename Struct>
std::vector<std::string> attributeNames(const std::vector<NumberField<Struct>>& fields) {
  std::vector<std::string> names;
  for (const NumberField<Struct>& f : fields) names.push_back(f.attribute);
  return names;
}

/// The attributes present, into `out`.
template <typename Struct>
void readNumberFields(const ParameterSource& e, const std::vector<NumberField<Struct>>& fields, Struct& out) {
  for (const NumberField<Struct>& f : fields)
    if (e.has(f.attribute)) out.*(f.member) = e.number(f.attribute);
}

/// Every field, in table order.
template <typename Struct>
void writeNumberFields(const Struct& values, const std::vector<NumberField<Struct>>& fields, ParameterSink& sink) {
  for (const NumberField<Struct>& f : fields) sink.number(f.attribute, values.*(f.member));
}

/// The fields that differ from Struct{}'s, in table order (none: no element).
template <typename Struct>
void writeChangedNumberFields(const Struct& values, const std::vector<NumberField<Struct>>& fields,
                              ParameterSink& sink) {
  const Struct defaults;
  for (const NumberField<Struct>& f : fields)
    if (!(values.*(f.member) == defaults.*(f.member))) sink.number(f.attribute, values.*(f.member));
}

}  // namespace myospace::families
