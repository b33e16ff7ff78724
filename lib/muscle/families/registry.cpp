/// @file registry.cpp
/// The built-in muscle families, in the order the Model checks their parameters and the
/// documentation lists them. A family added to the library is its file in this folder (which
/// CMake picks up by itself) and one line here: X(make<Name>Family), the function its file
/// defines. See muscle_family.h and docs/muscle-families.md.

#include "muscle/muscle_family.h"

// clang-format off
#define MYOSPACE_BUILT_IN_MUSCLE_FAMILIES(X) \
  X(makeThelen2003Family)                    \
  X(makeMillard2012Family)                   \
  X(makeDeGrooteFregly2016Family)            \
  X(makeSchutte1993Family)
// clang-format on

namespace myospace {

#define MYOSPACE_DECLARE_FAMILY(make) std::unique_ptr<const MuscleFamilyDefinition> make();
MYOSPACE_BUILT_IN_MUSCLE_FAMILIES(MYOSPACE_DECLARE_FAMILY)
#undef MYOSPACE_DECLARE_FAMILY

std::vector<std::unique_ptr<const MuscleFamilyDefinition>> makeBuiltInMuscleFamilies() {
  std::vector<std::unique_ptr<const MuscleFamilyDefinition>> families;
#define MYOSPACE_ADD_FAMILY(make) families.push_back(make());
  MYOSPACE_BUILT_IN_MUSCLE_FAMILIES(MYOSPACE_ADD_FAMILY)
#undef MYOSPACE_ADD_FAMILY
  return families;
}

}  // namespace myospace
