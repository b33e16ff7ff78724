// Test helper: PNG header parsing and pixel decoding (see png_check.h).

#include "png_check.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <vector>

#ifdef MYOSPACE_HAVE_ZLIB
#include <zlib.h>
#endif

namespace myospace::test {
namespace {

uint32_t bigEndian(const unsigned char* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

#ifdef MYOSPACE_HAVE_ZLIB
// PNG filter type 4 predictor
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

void decodePixels(const std::vector<unsigned char>& compressed, int channels, PngSummary& s) {
  const size_t stride = static_cast<size_t>(s.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * static_cast<size_t>(s.height));
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, compressed.data(), static_cast<uLong>(compressed.size())) != Z_OK ||
      size != raw.size())
    return;
  std::vector<unsigned char> previous(stride, 0), row(stride);
  std::set<uint32_t> colors;
  long differing = 0;
  uint32_t background = 0;
  s.pixels.reserve(static_cast<size_t>(s.width) * static_cast<size_t>(s.height));
  for (int y = 0; y < s.height; ++y) {
    const unsigned char* line = &raw[static_cast<size_t>(y) * (stride + 1)];
    const int filter = line[0];
    for (size_t i = 0; i < stride; ++i) {
      const int x = line[1 + i];
      const int a = i >= static_cast<size_t>(channels) ? row[i - channels] : 0;
      const int b = previous[i];
      const int c = i >= static_cast<size_t>(channels) ? previous[i - channels] : 0;
      int value = x;
      if (filter == 1) value = x + a;
      else if (filter == 2) value = x + b;
      else if (filter == 3) value = x + (a + b) / 2;
      else if (filter == 4) value = x + paeth(a, b, c);
      row[i] = static_cast<unsigned char>(value & 0xff);
    }
    for (int px = 0; px < s.width; ++px) {
      const unsigned char* p = &row[static_cast<size_t>(px) * channels];
      const uint32_t color = (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
      if (y == 0 && px == 0) background = color;
      s.pixels.push_back(color);
      if (color != background) ++differing;
      if (colors.size() < 4096) colors.insert(color);
    }
    previous = row;
  }
  s.decoded = true;
  s.distinct_colors = static_cast<long>(colors.size());
  s.non_background_fraction = static_cast<double>(differing) / (static_cast<double>(s.width) * s.height);
}
#endif

}  // namespace

PngSummary summarizePng(const std::string& path) {
  PngSummary s;
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) {
    s.error = "not a PNG file (signature)";
    return s;
  }
  std::vector<unsigned char> idat;
  int bit_depth = 0, color_type = -1, interlace = 0;
  bool ended = false;
  for (size_t at = 8; at + 12 <= bytes.size();) {
    const uint32_t length = bigEndian(&bytes[at]);
    const std::string type(bytes.begin() + static_cast<long>(at) + 4, bytes.begin() + static_cast<long>(at) + 8);
    if (at + 12 + length > bytes.size()) {
      s.error = "truncated chunk " + type;
      return s;
    }
    const unsigned char* data = &bytes[at + 8];
    if (type == "IHDR" && length >= 13) {
      s.width = static_cast<int>(bigEndian(data));
      s.height = static_cast<int>(bigEndian(data + 4));
      bit_depth = data[8];
      color_type = data[9];
      interlace = data[12];
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + length);
    } else if (type == "IEND") {
      ended = true;
      break;
    }
    at += 12 + length;
  }
  if (s.width <= 0 || !ended) {
    s.error = "no IHDR or IEND chunk";
    return s;
  }
  s.valid = true;
  s.idat_bytes = static_cast<long>(idat.size());
#ifdef MYOSPACE_HAVE_ZLIB
  if (bit_depth == 8 && interlace == 0 && (color_type == 2 || color_type == 6))
    decodePixels(idat, color_type == 2 ? 3 : 4, s);
#else
  (void)bit_depth;
  (void)color_type;
  (void)interlace;
#endif
  return s;
}

}  // namespace myospace::test
