/// @file osim_wrapping.cpp
/// stripWrapping() (--ignore-wrapping): the straight paths through the points, for models
/// from any reader.

#include "convert/convert.h"

namespace myospace {

void stripWrapping(ModelData& data, ConversionReport* report) {
  for (Muscle& m : data.muscles) {
    if (m.path.wraps.empty()) continue;
    if (report) {
      std::string names;
      for (const PathWrap& w : m.path.wraps) names += (names.empty() ? "" : ", ") + w.wrap_object;
      report->warnings.push_back(m.source.prefix() + "<muscle name=\"" + m.name + "\">: wrapping over " + names +
                                 " ignored (--ignore-wrapping): the path is the straight line through its points");
    }
    m.path.wraps.clear();
  }
  for (Actuator& a : data.actuators) {  // path actuators and springs wrap like muscles
    if (a.path.wraps.empty()) continue;
    if (report)
      report->warnings.push_back(a.source.prefix() + "<" + actuatorKindName(a.kind) + " name=\"" + a.name +
                                 "\">: wrapping ignored (--ignore-wrapping): the path is the straight line through "
                                 "its points");
    a.path.wraps.clear();
  }
  if (!data.wrap_objects.empty() && report)
    report->notes.push_back(std::to_string(data.wrap_objects.size()) + " wrap object(s) removed (--ignore-wrapping)");
  data.wrap_objects.clear();
}

}  // namespace myospace
