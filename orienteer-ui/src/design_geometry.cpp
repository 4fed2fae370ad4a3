#include "orienteer/ui/design_geometry.hpp"

#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <stdexcept>
#include <string>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

std::vector<double> designValues(const mm::Scene& scene, const mm::Configuration& q) {
    if (q.size() != scene.dimension())
        throw std::invalid_argument("designValues: expected " + std::to_string(scene.dimension()) +
                                    " values, got " + std::to_string(q.size()));
    const auto first = q.values.begin() + static_cast<long>(scene.firstParameter());
    return std::vector<double>(first, q.values.end());
}

SceneGeometry designGeometry(const mm::Scene& scene, const std::vector<double>& values,
                             SamplingResolution resolution) {
    bool own = values.size() == scene.parameters.size();
    for (std::size_t k = 0; own && k < values.size(); ++k)
        own = values[k] == scene.parameters[k].value;
    if (own) return SceneGeometry::of(scene, resolution);
    return SceneGeometry::of(mm::designAt(scene, values), resolution);
}

} // namespace orienteer::ui
