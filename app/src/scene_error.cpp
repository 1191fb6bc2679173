// Formatting of scene errors.
#include "rubble/app/scene_error.hpp"

namespace rubble::app {

SceneError sceneError(const std::string& file, const std::string& key, const std::string& value, const std::string& why) {
    std::string msg = file + ": " + key;
    if (!value.empty()) msg += " = " + value;
    return SceneError(msg + ": " + why);
}

}  // namespace rubble::app
