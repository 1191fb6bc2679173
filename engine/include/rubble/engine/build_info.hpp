// The build's identity: version, commit, build type, compiler, SIMD width. `rubble --version`
// prints it and every output file carries the version and the commit (docs/outputs.md).
#pragma once

#include <string>

namespace rubble {

struct BuildInfo {
    std::string version;     ///< the project's version (CMakeLists.txt), e.g. "0.1.0"
    std::string commit;      ///< git commit the build was made from (12 hex digits, "+dirty" with local changes)
    std::string build_type;  ///< CMAKE_BUILD_TYPE
    std::string compiler;    ///< compiler id and version
    int simd_doubles = 1;    ///< doubles in one native SIMD register of the DEM pair kernel
};

const BuildInfo& buildInfo();

/// Several lines for `rubble --version`: "rubble 0.1.0 (commit ...)", then build type, compiler, SIMD.
std::string versionText();

}  // namespace rubble
