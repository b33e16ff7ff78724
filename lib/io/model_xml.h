#pragma once
/// @file model_xml.h
/// The native XML model format (docs/model-format.md): reader and writer.
///
/// Reading is strict: an unknown element or attribute, a missing required value, a word
/// that is not a number, a non-finite number, a vector with the wrong number of
/// components, or an unknown enumeration word is an InputError naming the file, the line,
/// the element and the bad value. Every element's line (tinyxml2 GetLineNum()) is kept in
/// the model's SourceLocation fields, so the checks that Model's constructor makes name
/// the line too.
///
/// Writing uses round-trip number formatting, so write-then-read gives a model that
/// compares equal with sameModel() (model/model_compare.h).

#include <string>

#include "model/model.h"

namespace myospace {

/// Version of the format this library reads and writes (`<myospace_model version="1">`).
constexpr int kModelXmlVersion = 1;

/// The numeric attributes of a model file's <muscle> element (docs/model-format.md), each
/// with the MuscleParameters field it sets: the one list the reader, the writer and a
/// sweep's muscle[...].FIELD paths share.
struct MuscleNumberAttribute {
  const char* attribute;
  double MuscleParameters::*member;
};
const std::vector<MuscleNumberAttribute>& muscleNumberAttributes();

/// Reads and validates a model file.
/// @throws InputError if the file is missing or unreadable, is not well-formed XML, does
///         not follow the format, or describes an invalid model.
Model readModelXml(const std::string& path);

/// Parses and validates model XML held in memory; `file_name_for_messages` is the file
/// name used in error messages and SourceLocations.
/// @throws InputError as readModelXml().
Model parseModelXml(const std::string& text, const std::string& file_name_for_messages);

/// Parses model XML without the model-level validation (names resolved, topology,
/// parameter ranges), for tools that repair or convert models. Format errors still throw.
/// @throws InputError for malformed XML or anything that does not follow the format.
ModelData parseModelDataXml(const std::string& text, const std::string& file_name_for_messages);

/// The model as native XML text (UTF-8, indented, numbers with round-trip
/// precision). Curve-parameter blocks are written only for values that differ from the
/// defaults in muscle/muscle_parameters.h.
std::string modelToXml(const Model& model);
/// Same for unvalidated data (e.g. a converter's output before it is validated).
std::string modelDataToXml(const ModelData& data);

/// Writes modelToXml(model) to `path` atomically (a temporary file renamed into place):
/// the file is either complete or untouched.
/// @throws InputError if the file cannot be written.
void writeModelXml(const Model& model, const std::string& path);

}  // namespace myospace
