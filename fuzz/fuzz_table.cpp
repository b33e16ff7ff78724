// libFuzzer target: the table reader, as CSV and as OpenSim .sto/.mot (the first byte
// chooses), on the rest of the input.
#include "fuzz_support.h"
#include "io/table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string csv = myospace::fuzz::scratchPath(".csv"), sto = myospace::fuzz::scratchPath(".sto");
  if (size == 0) return 0;
  const std::string& path = (data[0] & 1) ? sto : csv;
  myospace::fuzz::writeInput(path, data + 1, size - 1);
  return myospace::fuzz::acceptInputErrors([&] { (void)myospace::readTable(path); });
}
