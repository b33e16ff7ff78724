#pragma once
/// @file model_compare.h
/// Semantic equality of two model descriptions, for round-trip tests (write then read
/// gives the same model) and for tools that diff models.

#include <string>

#include "model/model.h"

namespace myospace {

/// True if `a` and `b` describe the same model: every name, topology entry, number
/// (compared exactly), enum, function and muscle parameter is equal. Source locations
/// (file, line) are not compared.
/// @param first_difference if not null and the models differ, receives a description of
///        the first difference found, e.g. `bodies[2] "femur": mass: 9.3 vs 9.31`.
bool sameModel(const ModelData& a, const ModelData& b, std::string* first_difference = nullptr);

}  // namespace myospace
