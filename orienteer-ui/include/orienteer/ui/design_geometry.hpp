#pragma once
// The bodies as drawn at a configuration's design (docs/scene-format.md "Design parameters",
// thesis §9.7): a configuration's last values are its design parameters, and the shapes at those
// values are the file re-read with them (mapmakers designAt). The bodies keep their order, so a
// design's geometry stands in for the scene's own in WorkspacePicture and CollisionHighlight,
// which still pose the bodies with the whole scene (DOFs and parameters alike).
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/ui/body_geometry.hpp"

#include <vector>

namespace orienteer::ui {

/// The design parameters' values in q (its last Scene::parameters.size() values; empty for a
/// scene without parameters). std::invalid_argument when q has not Scene::dimension() values.
std::vector<double> designValues(const mapmakers::Scene& scene, const mapmakers::Configuration& q);

/// The geometry of every body of the design at `values` (one per Scene::parameters, in order):
/// SceneGeometry::of(designAt(scene, values)), or of the scene itself when `values` are its own.
/// Throws what designAt throws (a value outside its range: SceneError).
SceneGeometry designGeometry(const mapmakers::Scene& scene, const std::vector<double>& values,
                             SamplingResolution resolution = {});

} // namespace orienteer::ui
