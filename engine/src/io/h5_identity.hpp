// Private to the HDF5 writers and readers: a file's identity as root attributes (file_format.hpp):
// "format", "rubble_version", "rubble_commit", and the scalar string attributes they are made of.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace rubble::io {

/// A scalar fixed-length string attribute `name` on `object` (a file, group or dataset).
void writeStringAttribute(hid_t object, const char* name, std::string_view value, const std::filesystem::path& file);

/// The root attributes naming the file's format and the build that wrote it.
void writeFileIdentity(hid_t file, std::string_view format, const std::filesystem::path& path);

/// A scalar string attribute of `object`, fixed or variable length, trailing NULs and spaces dropped;
/// "" when there is none. Throws std::runtime_error naming the file when it is not a single string.
std::string readStringAttribute(hid_t object, const char* name, const std::filesystem::path& file);

}  // namespace rubble::io
