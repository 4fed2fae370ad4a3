// PreciseMap::build: the construction of thesis ch. 6 (one nomad) — and ch. 7/8 (several nomads,
// manipulators) — as a union over convex piece pairs of contact-constraint obstacles.
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "design_rates.hpp"
#include "tape_booleans.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/pose_chain.hpp"

#include "orienteer/kernel/memory_meter.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <memory>
#include <span>

namespace orienteer::mapmakers {

namespace {

const char* kCurvedMethods = "collDetBox, collDetBSD, isotropicBSD, L-collDetBSD or collDetPoint";

void refuseCurved(const Shape& shape, const std::string& what) {
    if (!shape.isCurved()) return;
    throw PreciseMapError(what +
                          " has a curved shape (ball): the analytic mapmaker maps polytopes "
                          "only; map this scene with " +
                          kCurvedMethods);
}

// How far vertex i of p can move over the parameter box (0 without design parameters).
double designReach(const ConvexPiece& p, std::size_t i, const std::vector<double>& maxShift) {
    double r = 0;
    if (p.vertexRates.empty()) return r;
    for (std::size_t k = 0; k < maxShift.size(); ++k)
        r += p.vertexRates[i][k].norm() * maxShift[k];
    return r;
}

// A ball holding piece p over every design, about `centre`.
struct Ball {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0;
};
Ball ballAbout(const ConvexPiece& p, const Eigen::Vector3d& centre,
               const std::vector<double>& maxShift) {
    Ball b{centre, 0};
    for (std::size_t i = 0; i < p.vertices.size(); ++i)
        b.radius =
            std::max(b.radius, (p.vertices[i] - centre).norm() + designReach(p, i, maxShift));
    return b;
}
// A ball holding every piece over every design, about their common box centre (or about
// `centre`).
Ball ballOf(std::span<const ConvexPiece> pieces, const std::vector<double>& maxShift,
            const Eigen::Vector3d* centre = nullptr) {
    Eigen::AlignedBox3d box;
    for (const ConvexPiece& p : pieces)
        for (const Eigen::Vector3d& v : p.vertices)
            box.extend(v);
    Ball b{centre ? *centre : box.center(), 0};
    for (const ConvexPiece& p : pieces)
        b.radius = std::max(b.radius, ballAbout(p, b.centre, maxShift).radius);
    return b;
}

// One collision pair's obstacle: the union over its piece pairs, each intersected with its
// separation guard, and the union intersected with the bodies' guard (contact_constraint.hpp
// PairObstacleBuilder::separationGuard; docs/maps.md "Separation guards"). The moving body's
// ball is about its frame origin, so that for a nomad against the world the guard reads the
// translation DOFs alone and interval bounds over a translation cell stay tight.
//
// Written straight into the map's tape (tape_booleans.hpp): each contact constraint is
// appended as it is made and its DAG dropped, so the build holds the tape so far and one
// constraint's DAG, never the whole obstacle's DAG beside its tape (docs/maps.md "Build memory").
struct GuardedPairs {
    kernel::TapeWriter& tape;
    std::vector<detail::Clause> pieces;
    void add(const PairObstacleBuilder& builder, const ConvexPiece& fixed,
             const ConvexPiece& moving, const std::vector<double>& shifts, ContactCounts* counts) {
        const Ball f = ballOf({&fixed, 1}, shifts), m = ballOf({&moving, 1}, shifts);
        const detail::Clause guard =
            tape.append(builder.separationGuard(f.centre, f.radius, m.centre, m.radius));
        std::vector<detail::Clause> halfspaces;
        builder.halfspaces(fixed, moving, counts,
                           [&](kernel::Set h) { halfspaces.push_back(tape.append(h)); });
        const detail::Clause parts[] = {guard, detail::exactIntersection(tape, halfspaces)};
        pieces.push_back(detail::exactIntersection(tape, parts));
    }
    void close(const PairObstacleBuilder& builder, const Ball& fixed, const Ball& moving,
               std::vector<detail::Clause>& into) {
        if (pieces.empty()) return;
        if (pieces.size() == 1) {
            into.push_back(pieces.front());
        } else {
            const detail::Clause guard = tape.append(
                builder.separationGuard(fixed.centre, fixed.radius, moving.centre, moving.radius));
            const detail::Clause parts[] = {guard, detail::exactUnion(tape, pieces)};
            into.push_back(detail::exactIntersection(tape, parts));
        }
        pieces.clear();
    }
};

Eigen::AlignedBox3d bounds(const ConvexPiece& p, const std::vector<double>& maxShift) {
    Eigen::AlignedBox3d b;
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(designReach(p, i, maxShift));
        b.extend(p.vertices[i] - r);
        b.extend(p.vertices[i] + r);
    }
    return b;
}

// Per parameter, the largest |p − p0| over its range.
std::vector<double> maxShifts(const Scene& scene) {
    std::vector<double> out;
    for (const Parameter& p : scene.parameters)
        out.push_back(std::max(p.value - p.lo, p.hi - p.value));
    return out;
}

} // namespace

namespace {

// One moving body of the scene: its world pose chain and convex pieces with the boxes they can
// reach over the DOF ranges.
struct MovingBody {
    std::string name;
    PoseChain chain;
    std::vector<ConvexPiece> pieces;
    std::vector<Eigen::AlignedBox3d> reach;
    Ball ball; ///< about the frame origin, over every design
};

std::vector<MovingBody> movingBodies(const Scene& scene, double tolerance, const DesignEnds& ends) {
    const std::vector<double> shifts = maxShifts(scene);
    std::vector<MovingBody> out;
    std::vector<std::vector<Dof>> armDofs(scene.manipulators.size());
    for (std::size_t i = 0; i < scene.dofs.size(); ++i)
        if (scene.dofRefs[i].owner == DofRef::Owner::Manipulator)
            armDofs[scene.dofRefs[i].body].push_back(scene.dofs[i]);
    for (const MovingRef& ref : scene.movingBodies()) {
        MovingBody b;
        b.name = scene.movingName(ref);
        refuseCurved(scene.movingShape(ref),
                     (ref.owner == MovingRef::Owner::Nomad ? "nomad '" : "link '") + b.name + "'");
        b.chain = ref.owner == MovingRef::Owner::Nomad
                      ? PoseChain::nomad(scene.nomads[ref.body].dofs)
                      : PoseChain::link(scene.manipulators[ref.body], armDofs[ref.body], ref.link);
        b.pieces = movingPieces(scene, ref);
        if (!scene.parameters.empty())
            attachDesignRates(
                scene, ends, [&ref](const Scene& s) { return movingPieces(s, ref); }, b.pieces,
                b.name);
        const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
        b.ball = ballOf(b.pieces, shifts, &origin);
        const auto [tLo, tHi] = b.chain.translationBounds();
        for (const ConvexPiece& p : b.pieces) {
            // Radius about the body origin (orientation independent), over every design.
            const double r = ballAbout(p, Eigen::Vector3d::Zero(), shifts).radius + 2 * tolerance;
            Eigen::AlignedBox3d reach(tLo - Eigen::Vector3d::Constant(r),
                                      tHi + Eigen::Vector3d::Constant(r));
            if (scene.dims == 2) {
                reach.min().z() = -1;
                reach.max().z() = 1;
            }
            b.reach.push_back(reach);
        }
        out.push_back(std::move(b));
    }
    return out;
}

} // namespace

PreciseMap PreciseMap::build(const Scene& scene, const PreciseBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const kernel::memory::PeakScope memory; // this build's own peak, not the process's
    if (scene.nomads.empty() && scene.manipulators.empty())
        throw PreciseMapError("scene '" + scene.name +
                              "' has no nomad and no manipulator: there is nothing to map");
    for (const Body& b : scene.obstacles)
        refuseCurved(b.shape, "obstacle '" + b.name + "'");
    const double tolerance = options.tolerance > 0 ? options.tolerance : 1e-9 * scene.size();
    const DesignEnds ends = designEnds(scene);
    const std::vector<double> shifts = maxShifts(scene);
    std::vector<MovingBody> bodies = movingBodies(scene, tolerance, ends);
    // The design parameters' dimensions and the values the pieces were taken at (§9.7).
    std::vector<kernel::Dimension> paramDims;
    std::vector<double> paramBase;
    for (const Parameter& p : scene.parameters) {
        paramDims.push_back(kernel::Dimension::named("param." + p.name));
        paramBase.push_back(p.value);
    }

    PreciseBuildInfo info;
    for (const MovingBody& b : bodies)
        info.nomadPieces += b.pieces.size();
    std::vector<std::vector<ConvexPiece>> obstacles;
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
        obstacles.push_back(obstaclePieces(scene, i));
        if (!scene.parameters.empty())
            attachDesignRates(
                scene, ends, [i](const Scene& s) { return obstaclePieces(s, i); }, obstacles.back(),
                "obstacle '" + scene.obstacles[i].name + "'");
        info.obstaclePieces += obstacles.back().size();
    }

    // The pairs of docs/scene-format.md "Collisions": body–obstacle with the obstacle fixed in the
    // world (ch. 6); body–body with body b fixed and body a moving relative to it (ch. 7 nomads,
    // ch. 8 links): the product space's obstacle is the union over all of them.
    const auto collisionList = collisionPairs(scene);
    kernel::TapeWriter tape;
    std::vector<detail::Clause> pairs;
    std::vector<std::unique_ptr<PairObstacleBuilder>> worldBuilders(bodies.size());
    std::size_t done = 0;
    for (const CollisionPair& cp : collisionList) {
        const MovingBody& a = bodies[cp.a];
        if (cp.bIsObstacle) {
            // One algebra per body against the world, shared by every obstacle piece.
            auto& slot = worldBuilders[cp.a];
            if (!slot)
                slot = std::make_unique<PairObstacleBuilder>(
                    RelativeMotion{scene.dims, a.chain, paramDims, paramBase, shifts},
                    options.contact);
            const PairObstacleBuilder& builder = *slot;
            GuardedPairs group{tape, {}};
            for (const ConvexPiece& op : obstacles[cp.b]) {
                const Eigen::AlignedBox3d ob = bounds(op, shifts);
                for (std::size_t k = 0; k < a.pieces.size(); ++k) {
                    if (!a.reach[k].intersects(ob)) {
                        ++info.piecePairsCulled;
                        continue;
                    }
                    group.add(builder, op, a.pieces[k], shifts, &info.counts);
                    ++info.piecePairs;
                }
            }
            group.close(builder, ballOf(obstacles[cp.b], shifts), a.ball, pairs);
        } else {
            const MovingBody& b = bodies[cp.b];
            const PairObstacleBuilder builder(RelativeMotion{scene.dims,
                                                             PoseChain::relative(b.chain, a.chain),
                                                             paramDims, paramBase, shifts},
                                              options.contact);
            ++info.bodyPairs;
            GuardedPairs group{tape, {}};
            for (std::size_t k = 0; k < a.pieces.size(); ++k)
                for (std::size_t l = 0; l < b.pieces.size(); ++l) {
                    if (!a.reach[k].intersects(b.reach[l])) {
                        ++info.piecePairsCulled;
                        continue;
                    }
                    group.add(builder, b.pieces[l], a.pieces[k], shifts, &info.counts);
                    ++info.piecePairs;
                }
            group.close(builder, b.ball, a.ball, pairs);
        }
        ++done;
        if (options.progress) options.progress(done, collisionList.size());
    }
    info.buildSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const detail::Clause root = detail::exactUnion(tape, pairs);
    std::vector<detail::Clause>().swap(pairs);
    // What the pairs were made from is not part of the map: not held while its tape is copied.
    std::vector<std::unique_ptr<PairObstacleBuilder>>().swap(worldBuilders);
    std::vector<MovingBody>().swap(bodies);
    std::vector<std::vector<ConvexPiece>>().swap(obstacles);
    kernel::Tape obstacle = tape.finish(root);
    PreciseMap map(scene.dofs, std::move(obstacle), tolerance, info);
    map.info_.peakBytes = memory.peakBytes(); // the map's own tape included
    return map;
}

} // namespace orienteer::mapmakers
