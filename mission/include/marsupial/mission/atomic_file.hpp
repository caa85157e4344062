// WriteFileAtomically: whole-file writes that never leave a half-written file behind.
#pragma once

#include <filesystem>
#include <string_view>

namespace marsupial {

/// Writes `content` to a temporary file beside `path` (`<path>.tmp<pid>`), then renames it over
/// `path`.
/// Throws std::runtime_error naming the path when the file cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace marsupial
