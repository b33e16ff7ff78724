#pragma once
/// @file frame_offset.h
/// A frame fixed on a body (model.h, force_elements.h).

#include "common/math.h"

namespace myospace {

/// A frame fixed on a body: origin position and body-fixed X-Y-Z Euler angles.
struct FrameOffset {
  Vec3 position = Vec3::Zero();     ///< m, in the body frame.
  Vec3 orientation = Vec3::Zero();  ///< rad, body-fixed X-Y-Z rotation sequence.
};

}  // namespace myospace
