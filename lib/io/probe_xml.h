#pragma once
/// @file probe_xml.h
/// Native XML for metabolics probes (docs/model-format.md, "Probes"): `<probes>` under the
/// root with `<umberger2010_metabolics>` and `<bhargava2004_metabolics>` children, each
/// with its `<muscle>` parameter elements. Internal to lib/io (used by model_xml.cpp;
/// exposes tinyxml2).

#include <vector>

#include <tinyxml2.h>

#include "io/xml_reader.h"
#include "model/model.h"

namespace myospace {

/// Reads the children of `<probes>` (strict, line numbers kept).
/// @throws InputError for anything that does not follow the format.
void readProbes(const xml::Element& probes, std::vector<MetabolicsProbe>& out);

/// Writes `<probes>` (nothing when `probes` is empty), every value explicit.
void writeProbes(tinyxml2::XMLPrinter& printer, const std::vector<MetabolicsProbe>& probes);

}  // namespace myospace
