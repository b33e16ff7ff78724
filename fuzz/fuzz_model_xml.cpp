// libFuzzer target: the native model reader (parse, then the model's validation) and its
// writer on what it accepted (which must read back).
#include "fuzz_support.h"
#include "io/model_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return myospace::fuzz::acceptInputErrors([&] {
    const myospace::Model model = myospace::parseModelXml(text, "fuzz.xml");
    // what was accepted writes and reads back (an InputError here would be a finding)
    try {
      (void)myospace::parseModelXml(myospace::modelToXml(model), "again.xml");
    } catch (const myospace::InputError& e) {
      std::fprintf(stderr, "accepted model does not read back: %s\n", e.what());
      std::abort();
    }
  });
}
