#pragma once
/// @file built_in_curves.h
/// The concrete curve objects behind three built-in families' MuscleCurves, for code that
/// studies one family (tests, Musculotendon's getThelenCurves() and the like). A new family
/// needs nothing here. Each MYO_DEMANDs that the curves are of its family.

#include "muscle/degroote_fregly2016_curves.h"
#include "muscle/millard2012_curves.h"
#include "muscle/muscle_family.h"
#include "muscle/thelen2003_curves.h"

namespace myospace {

const Thelen2003Curves& thelen2003CurvesOf(const MuscleCurves& curves);
const Millard2012Curves& millard2012CurvesOf(const MuscleCurves& curves);
const DeGrooteFregly2016Curves& deGrooteFregly2016CurvesOf(const MuscleCurves& curves);

}  // namespace myospace
