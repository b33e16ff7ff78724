#pragma once
// Test helper: what a PNG screenshot shows, enough to tell a rendered page from a blank one.

#include <cstdint>
#include <string>
#include <vector>

namespace myospace::test {

struct PngSummary {
  bool valid = false;        // signature, IHDR and IEND found
  std::string error;         // why not valid
  int width = 0, height = 0;
  long idat_bytes = 0;       // compressed image data
  bool decoded = false;      // pixels decoded (zlib, 8-bit RGB or RGBA)
  long distinct_colors = 0;  // among the decoded pixels (capped at 4096)
  double non_background_fraction = 0;  // pixels differing from the top-left pixel
  std::vector<uint32_t> pixels;  // decoded: 0xRRGGBB, row by row (empty when not decoded)
};

/// Reads a PNG file's header and, with zlib, its pixels.
PngSummary summarizePng(const std::string& path);

}  // namespace myospace::test
