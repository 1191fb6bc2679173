// A JSON output's identity and its check (json_identity.hpp).
#include "rubble/app/json_identity.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/engine/build_info.hpp"
#include "rubble/engine/io/file_format.hpp"

#include <stdexcept>
#include <string>

namespace rubble::app {

void stampIdentity(nlohmann::json& document, std::string_view format) {
    document["format"] = std::string(format);
    document["rubble_version"] = buildInfo().version;
    document["rubble_commit"] = buildInfo().commit;
}

void requireFormat(const nlohmann::json& document, std::string_view expected, const std::filesystem::path& file) {
    const auto text = [&](const char* key) {
        return document.is_object() && document.contains(key) && document[key].is_string() ? document[key].get<std::string>()
                                                                                            : std::string();
    };
    try {
        io::requireFormat(file, text("format"), expected, text("rubble_version"), text("rubble_commit"));
    } catch (const std::runtime_error& e) {
        throw SceneError(e.what());
    }
}

}  // namespace rubble::app
