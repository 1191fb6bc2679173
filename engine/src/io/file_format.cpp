// Refusal of an unknown file format (file_format.hpp).
#include "rubble/engine/io/file_format.hpp"
#include "rubble/engine/build_info.hpp"

#include <stdexcept>

namespace rubble::io {

void requireFormat(const std::filesystem::path& file, std::string_view found, std::string_view expected,
                   std::string_view version, std::string_view commit) {
    if (found == expected) return;
    const std::string written_by =
            version.empty() ? std::string() : "rubble " + std::string(version) + " (commit " + std::string(commit) + ")";
    const std::string reads = "this build (rubble " + buildInfo().version + ") reads \"" + std::string(expected) + "\"";
    if (found.empty())
        throw std::runtime_error(file.string() + ": names no format (expected \"" + std::string(expected) +
                                 "\"); is it a rubble file, or one written before formats were versioned? " + reads);
    throw std::runtime_error(file.string() + ": format \"" + std::string(found) + "\" is not one " + reads +
                             (written_by.empty() ? std::string() : "; it was written by " + written_by));
}

}  // namespace rubble::io
