// Whole-file output that never leaves a half-written file under its final name (DESIGN.md "Contracts").
#pragma once

#include <filesystem>
#include <string_view>

namespace rubble::io {

/// The name a file is written under until it is complete: "<path>.tmp".
std::filesystem::path temporaryPath(const std::filesystem::path& path);

/// Renames temporaryPath(path) over path (atomic on POSIX); throws std::runtime_error naming both files.
void commitTemporary(const std::filesystem::path& path);

/// Writes contents to temporaryPath(path), flushes it and renames it over path (replacing any
/// existing file); throws std::runtime_error naming the file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace rubble::io
