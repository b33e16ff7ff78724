/// @file simm_convert.cpp
/// convertSimm(): read a SIMM joint file and an optional muscle file, build the native model.

#include "convert/convert.h"
#include "convert/simm_build.h"
#include "convert/simm_files.h"

namespace myospace {

ModelData convertSimm(const std::string& joint_file, const std::string& muscle_file, const ConvertOptions& options,
                      ConversionReport* report) {
  ConversionReport local;
  ConversionReport& out = report ? *report : local;
  const SimmJointFile joints = readSimmJointFile(joint_file, options.lenient, out.warnings);
  if (muscle_file.empty()) {
    if (!joints.muscle_file.empty())
      out.notes.push_back(joint_file + ": names muscle_file " + joints.muscle_file +
                          "; not read (give the muscle file explicitly)");
    return buildSimmModel(joints, nullptr, options, out);
  }
  const SimmMuscleFile muscles = readSimmMuscleFile(muscle_file, options.lenient, out.warnings);
  return buildSimmModel(joints, &muscles, options, out);
}

}  // namespace myospace
