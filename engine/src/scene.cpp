// Scene helpers.
#include "rubble/engine/scene.hpp"

#include <algorithm>

namespace rubble {

double Scene::skin() const {
    if (settings.skin > 0.0) return settings.skin;
    if (particles.size() == 0) return 0.0;
    return 0.2 * *std::min_element(particles.r.begin(), particles.r.end());
}

}  // namespace rubble
