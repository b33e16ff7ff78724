#pragma once
/// @file model_probes.h
/// The Model's checks of its metabolics probes (docs/model-format.md, "Probes") and their
/// field-by-field comparison for sameModel(). Probes only read the muscles; they add no
/// state and no force.

#include <string>
#include <vector>

#include "model/model.h"

namespace myospace {

/// Probe names unique (among probes) and non-empty; every probe muscle a muscle of the
/// model, at most once per probe; parameters finite and in range (specific_tension > 0,
/// density > 0, ratio_slow_twitch_fibers in [0, 1], muscle_mass > 0; the Bhargava
/// maintenance curve with >= 2 points, x strictly increasing).
/// @throws InputError naming file:line, the element and the bad value.
void checkMetabolicsProbes(const ModelData& data);

/// True when equal; else the first difference ("probes[0] "m".gain: 1 vs 2") in *difference.
bool sameMetabolicsProbes(const std::vector<MetabolicsProbe>& a, const std::vector<MetabolicsProbe>& b,
                          std::string* difference);

}  // namespace myospace
