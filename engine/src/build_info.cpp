// The build's identity (build_info.hpp): the version and build settings from CMake's compile
// definitions, the commit from the header cmake/build_info.cmake writes at every build.
#include "rubble/engine/build_info.hpp"
#include "rubble/engine/dem/lanes.hpp"

#include "rubble_build_commit.hpp"

namespace rubble {

const BuildInfo& buildInfo() {
    static const BuildInfo info{RUBBLE_VERSION, RUBBLE_COMMIT, RUBBLE_BUILD_TYPE, RUBBLE_COMPILER, dem::kLanes};
    return info;
}

std::string versionText() {
    const BuildInfo& b = buildInfo();
    return "rubble " + b.version + " (commit " + b.commit + ")\nbuild type: " + b.build_type + "\ncompiler: " + b.compiler +
           "\nSIMD: " + std::to_string(b.simd_doubles) + " doubles per register (" + std::to_string(64 * b.simd_doubles) +
           "-bit)\n";
}

}  // namespace rubble
