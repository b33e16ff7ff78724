// libFuzzer target: the scenario reader (tables it names are read relative to a scratch
// directory that holds none, so a table reference ends in an InputError).
#include "fuzz_support.h"
#include "io/scenario_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return myospace::fuzz::acceptInputErrors(
      [&] { (void)myospace::parseScenarioXml(text, "fuzz.xml", "/nonexistent-myospace-fuzz"); });
}
