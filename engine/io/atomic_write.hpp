// Atomic file replacement: outputs appear complete or not at all, so a crash,
// a full disk or an exception never leaves a half-written image for a test
// harness to pick up.
#pragma once

#include <filesystem>
#include <functional>

namespace skyglass::io {

/// Calls `writer(tmp)` to write the whole file at `tmp`, a fresh uniquely
/// named file in the same directory as `path` (so the final rename never
/// crosses file systems), then fsyncs it and renames it over `path`.
/// Creates missing parent directories first. If `writer` or any step throws,
/// the temporary file is removed and the exception propagates; an existing
/// file at `path` is left untouched. Own failures throw IoError naming `path`.
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(const std::filesystem::path& tmp)>& writer);

}  // namespace skyglass::io
