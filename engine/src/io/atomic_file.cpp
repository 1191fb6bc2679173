// Write-to-temporary-then-rename, the protocol behind every output file of a run.
#include "rubble/engine/io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rubble::io {

std::filesystem::path temporaryPath(const std::filesystem::path& path) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    return tmp;
}

void commitTemporary(const std::filesystem::path& path) {
    const std::filesystem::path tmp = temporaryPath(path);
    std::error_code error;
    std::filesystem::rename(tmp, path, error);
    if (error) {
        throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + path.string() +
                                 "': " + error.message());
    }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
    const std::filesystem::path tmp = temporaryPath(path);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();  // flushes; sets failbit if opening, writing or flushing failed
    if (!out) throw std::runtime_error("cannot write file '" + tmp.string() + "'");
    commitTemporary(path);
}

}  // namespace rubble::io
