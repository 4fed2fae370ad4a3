#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "design_cache.hpp"

#include "body_cells.hpp"
#include "body_poses.hpp"
#include "mesh_surface.hpp"
#include "orienteer/mapmakers/truth/separating_axis.hpp"

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <atomic>
#include <limits>
#include <optional>

namespace orienteer::mapmakers {

namespace {

using truth::ConvexCell;

// One cell with its FCL geometry (in the body's frame, placed by `local`), the same for the cell
// eroded by half the tolerance, and a bounding sphere for culling.
struct CellGeometry {
    ConvexCell cell;
    /// Two cells' overlap is thicker than the tolerance (contains a ball of that diameter) iff
    /// their eroded forms meet. Empty when nothing is left of the cell.
    std::optional<ConvexCell> eroded;
    std::shared_ptr<fcl::CollisionGeometryd> geometry, erodedGeometry;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity(); ///< FCL frame in the body frame
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();  ///< in the body frame
    double sphereRadius = 0;
    /// 3-D scenes with meshes: the cell's boundary, to test against mesh surfaces.
    std::optional<truth::MeshSurface> surface;
};

struct BodyGeometry {
    std::string name;
    std::vector<CellGeometry> cells;
    std::vector<truth::MeshSurface> meshes; ///< 3-D mesh surfaces, in the body frame
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero(); ///< bounds every cell's sphere
    double sphereRadius = 0;
};

// 2-D cells are prisms over z ∈ [−h, h], the same h for every body, so the distance of two
// prisms is the planar distance of their sections and they overlap iff the sections do. A ball
// is centred in its FCL frame, which `local` then places at the ball's centre.
std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const ConvexCell& cell, int dims,
                                                     double halfHeight) {
    if (cell.isBall) {
        if (dims == 3) return std::make_shared<fcl::Sphered>(cell.radius);
        return std::make_shared<fcl::Cylinderd>(cell.radius, 2 * halfHeight);
    }
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    auto faces = std::make_shared<std::vector<int>>();
    int faceCount = 0;
    if (dims == 2) {
        const int n = static_cast<int>(cell.vertices.size()); // counter-clockwise
        for (const auto& v : cell.vertices)
            vertices->emplace_back(v.x(), v.y(), -halfHeight);
        for (const auto& v : cell.vertices)
            vertices->emplace_back(v.x(), v.y(), halfHeight);
        faces->push_back(n); // bottom, outward is −z
        for (int i = n - 1; i >= 0; --i)
            faces->push_back(i);
        faces->push_back(n); // top
        for (int i = 0; i < n; ++i)
            faces->push_back(n + i);
        for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            faces->insert(faces->end(), {4, i, j, n + j, n + i});
        }
        faceCount = n + 2;
    } else {
        vertices->assign(cell.vertices.begin(), cell.vertices.end());
        for (const auto& t : cell.triangles)
            faces->insert(faces->end(), {3, t[0], t[1], t[2]});
        faceCount = static_cast<int>(cell.triangles.size());
    }
    return std::make_shared<fcl::Convexd>(vertices, faceCount, faces);
}

CellGeometry makeCell(ConvexCell cell, int dims, double halfHeight, double tolerance) {
    CellGeometry out;
    out.geometry = fclGeometry(cell, dims, halfHeight);
    out.eroded = truth::erodedCell(cell, dims, tolerance / 2);
    if (out.eroded) out.erodedGeometry = fclGeometry(*out.eroded, dims, halfHeight);
    if (cell.isBall) out.local.translation() = cell.center;
    auto [c, r] = truth::boundingSphere(cell);
    out.sphereCenter = c;
    out.sphereRadius = r; // 2-D: the planar circle, as every prism spans the same z interval
    out.cell = std::move(cell);
    return out;
}

BodyGeometry makeBody(const std::string& name, std::vector<ConvexCell> cells,
                      std::vector<truth::MeshSurface> meshes, bool withSurfaces, int dims,
                      double halfHeight, double tolerance) {
    BodyGeometry body;
    body.name = name;
    for (auto& c : cells) {
        body.cells.push_back(makeCell(std::move(c), dims, halfHeight, tolerance));
        if (withSurfaces && !body.cells.back().cell.isBall)
            body.cells.back().surface = truth::cellSurface(body.cells.back().cell);
    }
    body.meshes = std::move(meshes);
    std::vector<std::pair<Eigen::Vector3d, double>> spheres;
    for (const auto& c : body.cells)
        spheres.emplace_back(c.sphereCenter, c.sphereRadius);
    for (const auto& m : body.meshes)
        spheres.emplace_back(m.sphereCenter, m.sphereRadius);
    if (spheres.empty()) return body;
    Eigen::AlignedBox3d box;
    for (const auto& [c, r] : spheres) {
        box.extend(c + Eigen::Vector3d::Constant(r));
        box.extend(c - Eigen::Vector3d::Constant(r));
    }
    body.sphereCenter = box.center();
    for (const auto& [c, r] : spheres)
        body.sphereRadius = std::max(body.sphereRadius, (c - body.sphereCenter).norm() + r);
    return body;
}

// `tolerance`: FCL's own GJK reports shapes as colliding when they are within it of touching
// (default 1e-6, which would swamp the checker's tolerance near contact).
bool collide(fcl::GJKSolverType solver, double tolerance, const fcl::CollisionGeometryd& a,
             const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
             const fcl::Transform3d& tb) {
    fcl::CollisionRequestd request; // boolean GJK: no contacts, so no EPA
    request.gjk_solver_type = solver;
    request.gjk_tolerance = tolerance;
    fcl::CollisionResultd result;
    fcl::collide(&a, ta, &b, tb, request, result);
    return result.isCollision();
}

double distance(fcl::GJKSolverType solver, const fcl::CollisionGeometryd& a,
                const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
                const fcl::Transform3d& tb) {
    fcl::DistanceRequestd request; // unsigned GJK distance: no EPA
    request.gjk_solver_type = solver;
    request.distance_tolerance = 1e-12;
    fcl::DistanceResultd result;
    fcl::distance(&a, ta, &b, tb, request, result);
    return std::max(0.0, result.min_distance);
}

} // namespace

struct InterferenceChecker::Impl {
    Scene scene; ///< a copy: the checker does not depend on the caller's scene
    double tolerance = 0;
    /// Scenes with design parameters: the checkers of other designs than the scene's own.
    std::unique_ptr<truth::DesignCache<InterferenceChecker>> designs;
    double gjkTolerance = 0; ///< GJK's own convergence tolerance, far below `tolerance`
    int dims = 2;
    double halfHeight = 1;
    std::vector<BodyGeometry> obstacles;
    std::vector<BodyGeometry> moving;
    std::vector<truth::BodyPair> pairs;
    mutable std::atomic<std::size_t> disagreements{0};
    mutable std::atomic<std::size_t> containments{0};

    struct CellResult {
        bool prohibited = false;
        double distance = 0; ///< ≥ 0; 0 when overlapping
    };

    // One cell pair. Whether the eroded cells meet is asked of FCL's own GJK solver and of
    // libccd's; each alone is wrong on some inputs. On the bundled scenes FCL's own solver missed
    // overlaps 0.14 deep that libccd and the separating-axis test both see, libccd called cells
    // 1e-8 apart meeting, and FCL's own distance put cells 2e-8 apart at 0.08. libccd's GJK
    // distance of the whole cells, when above the tolerance, is its answer "apart". Where the two
    // disagree the separating-axis test decides, and the disagreement is counted; a contact
    // (distance within the tolerance) is confirmed by the other solver's distance likewise.
    CellResult decide(const CellGeometry& a, const Eigen::Isometry3d& ta, const CellGeometry& b,
                      const Eigen::Isometry3d& tb, std::size_t& disputes) const {
        const fcl::Transform3d fa(ta * a.local), fb(tb * b.local);
        const bool erodable = a.erodedGeometry && b.erodedGeometry;
        auto exactMeet = [&] {
            ++disputes;
            return truth::exactGap(*a.eroded, ta, *b.eroded, tb, dims) < 0;
        };
        bool settled = !erodable; // whether the eroded cells meet is decided (and they do not)
        bool indep = false;
        if (erodable) {
            indep =
                collide(fcl::GST_INDEP, gjkTolerance, *a.erodedGeometry, fa, *b.erodedGeometry, fb);
            if (indep) {
                if (collide(fcl::GST_LIBCCD, gjkTolerance, *a.erodedGeometry, fa, *b.erodedGeometry,
                            fb) ||
                    exactMeet())
                    return {true, 0};
                settled = true;
            }
        }
        double d = distance(fcl::GST_LIBCCD, *a.geometry, fa, *b.geometry, fb);
        if (d > tolerance) return {false, d}; // both solvers: the eroded cells do not meet
        if (!settled &&
            collide(fcl::GST_LIBCCD, gjkTolerance, *a.erodedGeometry, fa, *b.erodedGeometry, fb) &&
            exactMeet())
            return {true, 0};
        if (distance(fcl::GST_INDEP, *a.geometry, fa, *b.geometry, fb) > tolerance) {
            ++disputes;
            d = std::max(0.0, truth::exactGap(a.cell, ta, b.cell, tb, dims));
        }
        return {false, d};
    }

    // Largest δ such that the two cells eroded by δ still meet (the radius of the largest ball
    // inside both), by bisection on the exact test; only for reports.
    double overlapDepth(const CellGeometry& a, const Eigen::Isometry3d& ta, const CellGeometry& b,
                        const Eigen::Isometry3d& tb) const {
        double lo = tolerance / 2;
        double hi = std::max(lo, std::min(a.sphereRadius, b.sphereRadius));
        for (int i = 0; i < 40 && hi - lo > 1e-12 * hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            const auto ea = truth::erodedCell(a.cell, dims, mid);
            const auto eb = truth::erodedCell(b.cell, dims, mid);
            const bool still = ea && eb && truth::exactGap(*ea, ta, *eb, tb, dims) < 0;
            (still ? lo : hi) = mid;
        }
        return lo;
    }

    // Two surfaces, one at least a mesh's (mesh_surface.hpp). Crossing faces: FCL's triangle
    // tests give each crossing a local depth, and an overlap deeper than the tolerance is
    // prohibited, a shallower one contact. Surfaces that do not cross overlap as solids only when
    // one holds the other, which a vertex of each component decides; that case is counted, as it
    // is the one FCL's surface test alone would miss. The depth then reported is the surfaces'
    // distance, a lower bound.
    struct SurfaceResult {
        bool prohibited = false;
        double distance = 0, depth = 0;
    };
    SurfaceResult surfacePair(const truth::MeshSurface& a, const Eigen::Isometry3d& ta,
                              const truth::MeshSurface& b, const Eigen::Isometry3d& tb,
                              bool full) const {
        const double gap =
            (ta * a.sphereCenter - tb * b.sphereCenter).norm() - a.sphereRadius - b.sphereRadius;
        if (!full && gap > 2 * tolerance) return {false, gap, 0};
        const fcl::Transform3d fa(ta), fb(tb);
        fcl::CollisionRequestd request;
        request.enable_contact = true;
        request.num_max_contacts = 256;
        fcl::CollisionResultd result;
        fcl::collide(a.bvh.get(), fa, b.bvh.get(), fb, request, result);
        if (result.isCollision()) {
            double depth = 0;
            for (std::size_t i = 0; i < result.numContacts(); ++i)
                depth = std::max(depth, result.getContact(i).penetration_depth);
            if (depth > tolerance) return {true, 0, depth};
            return {false, 0, 0};
        }
        fcl::DistanceRequestd dRequest;
        fcl::DistanceResultd dResult;
        fcl::distance(a.bvh.get(), fa, b.bvh.get(), fb, dRequest, dResult);
        const double d = std::max(0.0, dResult.min_distance);
        const Eigen::Isometry3d aInB = tb.inverse() * ta, bInA = aInB.inverse();
        bool held = false;
        for (int v : a.representatives)
            held = held || b.contains(aInB * a.vertices[v]);
        for (int v : b.representatives)
            held = held || a.contains(bInA * b.vertices[v]);
        if (held && d > tolerance) {
            containments.fetch_add(1, std::memory_order_relaxed);
            return {true, 0, d};
        }
        return {false, d, 0};
    }

    struct PairResult {
        bool prohibited = false;
        double distance = std::numeric_limits<double>::infinity(); ///< 0 when overlapping
        double depth = 0;                                          ///< prohibited: overlap depth
    };

    PairResult pairResult(const BodyGeometry& a, const Eigen::Isometry3d& ta, const BodyGeometry& b,
                          const Eigen::Isometry3d& tb, bool full, std::size_t& disputes) const {
        PairResult r;
        const double bodyGap =
            (ta * a.sphereCenter - tb * b.sphereCenter).norm() - a.sphereRadius - b.sphereRadius;
        if (!full && bodyGap > 2 * tolerance) { // a lower bound: the pair is safe
            r.distance = bodyGap;
            return r;
        }
        const Eigen::Isometry3d bInA = ta.inverse() * tb;
        for (const auto& ca : a.cells) {
            const Eigen::Vector3d centre = ta * ca.sphereCenter;
            for (const auto& cb : b.cells) {
                const double gap =
                    (centre - tb * cb.sphereCenter).norm() - ca.sphereRadius - cb.sphereRadius;
                if (!full && gap > 2 * tolerance) {
                    r.distance = std::min(r.distance, gap);
                    continue;
                }
                // Exact and cheaper than GJK: a facet plane with the other cell beyond it.
                if (!full && truth::apartByFacets(ca.cell, cb.cell, bInA, 2 * tolerance)) {
                    r.distance = std::min(r.distance, 2 * tolerance);
                    continue;
                }
                const CellResult c = decide(ca, ta, cb, tb, disputes);
                if (c.prohibited) {
                    r.prohibited = true;
                    r.distance = 0;
                    if (!full) return r;
                    r.depth = std::max(r.depth, 2 * overlapDepth(ca, ta, cb, tb));
                    continue;
                }
                r.distance = std::min(r.distance, c.distance);
            }
        }
        if (a.meshes.empty() && b.meshes.empty()) return r;
        auto surfaces = [](const BodyGeometry& g) {
            std::vector<std::pair<const truth::MeshSurface*, bool>> out; // (surface, is a mesh)
            for (const auto& m : g.meshes)
                out.emplace_back(&m, true);
            for (const auto& c : g.cells)
                if (c.surface) out.emplace_back(&*c.surface, false);
            return out;
        };
        for (const auto& [sa, meshA] : surfaces(a))
            for (const auto& [sb, meshB] : surfaces(b)) {
                if (!meshA && !meshB) continue; // two cells: decided above
                const SurfaceResult s = surfacePair(*sa, ta, *sb, tb, full);
                if (s.prohibited) {
                    r.prohibited = true;
                    r.distance = 0;
                    r.depth = std::max(r.depth, s.depth);
                    if (!full) return r;
                    continue;
                }
                r.distance = std::min(r.distance, s.distance);
            }
        return r;
    }

    CheckReport run(const Configuration& q, bool full) const {
        const std::vector<Eigen::Isometry3d> poses = truth::bodyPoses(scene, q);
        const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
        CheckReport report;
        bool haveWorst = false;
        double worstKey = std::numeric_limits<double>::infinity();
        for (const auto& pair : pairs) {
            const BodyGeometry& a = moving[pair.a];
            const BodyGeometry& b = pair.withObstacle ? obstacles[pair.b] : moving[pair.b];
            const Eigen::Isometry3d& tb = pair.withObstacle ? identity : poses[pair.b];
            const PairResult res =
                pairResult(a, poses[pair.a], b, tb, full, report.solverDisagreements);
            PairReport pr;
            pr.a = a.name;
            pr.b = b.name;
            double key = res.distance;
            if (res.prohibited) {
                pr.classification = Classification::Prohibited;
                pr.penetration = res.depth;
                key = -tolerance - res.depth;
            } else {
                pr.distance = res.distance;
                if (res.distance <= tolerance) pr.classification = Classification::Contact;
            }
            if (pr.classification != Classification::Safe) report.colliding.push_back(pr);
            if (!haveWorst || key < worstKey) {
                worstKey = key;
                report.worst = pr;
                haveWorst = true;
            }
            if (!full && pr.classification == Classification::Prohibited) break;
        }
        report.classification = report.worst.classification;
        if (report.solverDisagreements > 0)
            disagreements.fetch_add(report.solverDisagreements, std::memory_order_relaxed);
        return report;
    }
};

InterferenceChecker::InterferenceChecker(const Scene& scene, double tolerance)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.scene = scene;
    m.tolerance = tolerance > 0 ? tolerance : 1e-9 * scene.size();
    m.gjkTolerance = 1e-3 * m.tolerance;
    if (!scene.parameters.empty())
        m.designs = std::make_unique<truth::DesignCache<InterferenceChecker>>(m.scene, m.tolerance);
    m.dims = scene.dims;
    m.halfHeight = scene.size();
    // In 3-D a mesh is a surface; every other cell then also needs its surface to meet it.
    std::vector<std::vector<truth::MeshSurface>> obstacleMeshes(scene.obstacles.size());
    std::vector<std::vector<ConvexCell>> obstacleCells(scene.obstacles.size());
    const auto bodies = truth::movingBodiesOf(scene);
    std::vector<std::vector<truth::MeshSurface>> movingMeshes(bodies.size());
    std::vector<std::vector<ConvexCell>> movingCells(bodies.size());
    bool anyMesh = false;
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
        try {
            obstacleCells[i] = truth::obstacleCells(scene, i, obstacleMeshes[i]);
        } catch (const truth::CellError& e) {
            throw CheckerError("obstacle '" + scene.obstacles[i].name +
                               "': not supported by the checker: " + e.what());
        }
        anyMesh = anyMesh || !obstacleMeshes[i].empty();
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
        try {
            movingCells[i] = truth::movingCells(*bodies[i].shape, m.dims, movingMeshes[i]);
        } catch (const truth::CellError& e) {
            throw CheckerError("body '" + bodies[i].name +
                               "': not supported by the checker: " + e.what());
        }
        anyMesh = anyMesh || !movingMeshes[i].empty();
    }
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
        const std::string& name = scene.obstacles[i].name;
        try {
            m.obstacles.push_back(makeBody(name, std::move(obstacleCells[i]),
                                           std::move(obstacleMeshes[i]), anyMesh, m.dims,
                                           m.halfHeight, m.tolerance));
        } catch (const truth::CellError& e) {
            throw CheckerError("obstacle '" + name +
                               "': not supported by the checker: " + e.what());
        }
    }
    for (std::size_t i = 0; i < bodies.size(); ++i)
        m.moving.push_back(makeBody(bodies[i].name, std::move(movingCells[i]),
                                    std::move(movingMeshes[i]), anyMesh, m.dims, m.halfHeight,
                                    m.tolerance));
    m.pairs = truth::bodyPairs(scene);
}

InterferenceChecker::~InterferenceChecker() = default;
InterferenceChecker::InterferenceChecker(InterferenceChecker&&) noexcept = default;
InterferenceChecker& InterferenceChecker::operator=(InterferenceChecker&&) noexcept = default;

Classification InterferenceChecker::classify(const Configuration& q) const {
    if (!impl_->designs) return impl_->run(q, false).classification;
    const auto [design, dofs] = impl_->designs->at(q);
    return design ? design->classify(dofs) : impl_->run(dofs, false).classification;
}

CheckReport InterferenceChecker::check(const Configuration& q) const {
    if (!impl_->designs) return impl_->run(q, true);
    const auto [design, dofs] = impl_->designs->at(q);
    return design ? design->check(dofs) : impl_->run(dofs, true);
}

double InterferenceChecker::tolerance() const {
    return impl_->tolerance;
}

std::size_t InterferenceChecker::solverDisagreements() const {
    return impl_->disagreements.load(std::memory_order_relaxed);
}

std::size_t InterferenceChecker::containmentsFound() const {
    return impl_->containments.load(std::memory_order_relaxed);
}

} // namespace orienteer::mapmakers
