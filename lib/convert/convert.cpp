#include "convert/convert.h"

#include <cctype>

#include "io/model_xml.h"
#include "io/xml_reader.h"

namespace myospace {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

Model loadModelFiles(const std::vector<std::string>& files, const ConvertOptions& options,
                     ConversionReport* report) {
  if (files.size() == 1 && endsWith(files[0], ".xml")) {
    if (!options.ignore_wrapping) return readModelXml(files[0]);
    ModelData data = parseModelDataXml(xml::readTextFile(files[0], "model file"), files[0]);
    stripWrapping(data, report);
    return Model(std::move(data));
  }
  if (files.size() == 1 && endsWith(files[0], ".osim")) return Model(convertOsim(files[0], options, report));
  std::string jnt, msl;
  bool recognised = !files.empty() && files.size() <= 2;
  for (const std::string& f : files) {
    if (endsWith(f, ".jnt") && jnt.empty())
      jnt = f;
    else if (endsWith(f, ".msl") && msl.empty())
      msl = f;
    else
      recognised = false;
  }
  if (recognised && !jnt.empty()) return Model(convertSimm(jnt, msl, options, report));
  std::string list;
  for (const std::string& f : files) list += (list.empty() ? "" : " ") + f;
  throw InputError("cannot read model from \"" + list +
                   "\": give one native .xml, one OpenSim .osim, or a SIMM .jnt with an optional .msl");
}

}  // namespace myospace
