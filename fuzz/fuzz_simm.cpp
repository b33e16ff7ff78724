// libFuzzer target: the SIMM preprocessor and joint-file reader (the input as a .jnt),
// and the muscle-file reader (the input as a .msl over a fixed one-joint model).
#include "convert/convert.h"
#include "fuzz_support.h"

namespace {

const char* const kJoint = R"(name fuzz
gravity -Y
beginsegment ground
endsegment
beginsegment arm
mass 1.0
masscenter 0.0 -0.2 0.0
inertia 0.01 0.0 0.0 0.0 0.01 0.0 0.0 0.0 0.01
endsegment
begingencoord elbow
range 0.0 150.0
endgencoord
beginjoint shoulder
segments ground arm
order t r1 r2 r3
axis1 1.0 0.0 0.0
axis2 0.0 1.0 0.0
axis3 0.0 0.0 1.0
tx constant 0.0
ty constant 0.0
tz constant 0.0
r1 constant 0.0
r2 constant 0.0
r3 function f1(elbow)
endjoint
beginfunction f1
(0.0, 0.0)
(150.0, 150.0)
endfunction
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string jnt = myospace::fuzz::scratchPath(".jnt"), fixed = myospace::fuzz::scratchPath("_fixed.jnt"),
                           msl = myospace::fuzz::scratchPath(".msl");
  static const bool fixed_written = [&] {
    myospace::fuzz::writeInput(fixed, reinterpret_cast<const uint8_t*>(kJoint), std::char_traits<char>::length(kJoint));
    return true;
  }();
  (void)fixed_written;
  myospace::fuzz::writeInput(jnt, data, size);
  myospace::fuzz::writeInput(msl, data, size);
  for (const bool lenient : {false, true}) {
    myospace::ConvertOptions options;
    options.lenient = lenient;
    myospace::fuzz::acceptInputErrors([&] { (void)myospace::convertSimm(jnt, "", options); });
    myospace::fuzz::acceptInputErrors([&] { (void)myospace::convertSimm(fixed, msl, options); });
  }
  return 0;
}
