#pragma once
// Output files written atomically: a reader (or a crash, or Ctrl-C) sees the old file or the new
// one, never half of one.

#include <string>

namespace grainlab {

/// Writes `text` to a temporary file beside `path`, then renames it onto `path`; throws
/// std::runtime_error naming the file if it cannot be written.
void write_atomic(const std::string& path, const std::string& text);

} // namespace grainlab
