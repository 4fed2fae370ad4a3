#pragma once
// Bridging open rims (docs/scene-format.md "Meshes", repair step 6): a surface modelled with a
// hole through a slab but without the hole's side walls has two open boundary loops, one in the
// slab's top face and one in its bottom face. The walls are put back as a ruled band of
// triangles between the two loops, so that the component can bound a solid.
//
// Only pairs that cannot be mistaken are bridged: both loops planar, in parallel planes a
// positive distance apart, running opposite ways (as the two rims of a tube do on a consistently
// oriented surface), in the same connected component, each holding the other's centroid when
// projected along the planes' normal, and each the other's only such partner. Whether the band
// leaves the surface embedded is checked later, with the rest of the component (exact
// self-intersection test): a band through other faces makes the component "self-intersecting".
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace orienteer::mapmakers::mesh {

/// Adds the bands to `tris` (oriented to agree with the loops' faces) and returns how many rim
/// pairs were bridged. `component` gives each face's connected component; `eps` is the distance
/// within which points count as coplanar.
std::size_t bridgeRims(const std::vector<Eigen::Vector3d>& v, std::vector<std::array<int, 3>>& tris,
                       const std::vector<int>& component, double eps);

} // namespace orienteer::mapmakers::mesh
