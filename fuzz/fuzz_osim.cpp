// libFuzzer target: the OpenSim .osim importer, strict and lenient, then the model check.
#include "convert/convert.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = myospace::fuzz::scratchPath(".osim");
  myospace::fuzz::writeInput(path, data, size);
  for (const bool lenient : {false, true}) {
    myospace::ConvertOptions options;
    options.lenient = lenient;
    myospace::fuzz::acceptInputErrors([&] {
      myospace::ConversionReport report;
      (void)myospace::Model(myospace::convertOsim(path, options, &report));
    });
  }
  return 0;
}
