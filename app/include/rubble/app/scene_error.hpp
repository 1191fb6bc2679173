// Bad input at the boundary: one line naming the file, the key and the value at fault (exit 2).
#pragma once

#include <stdexcept>
#include <string>

namespace rubble::app {

struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// "FILE: KEY = VALUE: WHY"
SceneError sceneError(const std::string& file, const std::string& key, const std::string& value, const std::string& why);

}  // namespace rubble::app
