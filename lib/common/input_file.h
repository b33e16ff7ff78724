#pragma once
/// @file input_file.h
/// Reading an input file whole, bounded: only regular files (a directory, a FIFO or a
/// device such as /dev/zero is refused before it is opened, so nothing blocks or reads
/// without end) and at most a given size.

#include <cstdint>
#include <string>

namespace myospace {

/// The largest input file read by default: 256 MB, far above any model, scenario or
/// trajectory table here (the largest shared .osim is ~3 MB), far below the memory.
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t(256) << 20;

/// The contents of `path`. `what` names the file's role in messages ("model file").
/// @throws InputError naming the path when it is absent, not a regular file, larger than
///         `max_bytes`, or unreadable.
std::string readInputFile(const std::string& path, const char* what, std::uintmax_t max_bytes = kMaxInputFileBytes);

/// The same checks without reading: @throws InputError as readInputFile() does.
void requireReadableInputFile(const std::string& path, const char* what,
                              std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace myospace
