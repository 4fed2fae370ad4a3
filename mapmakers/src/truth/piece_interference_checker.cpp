#include "orienteer/mapmakers/truth/piece_interference_checker.hpp"

#include "design_cache.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <limits>
#include <optional>

namespace orienteer::mapmakers {

namespace {

// One convex piece as an FCL geometry in its body's frame, with a bounding sphere for culling.
struct FclPiece {
    ConvexPiece piece;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    /// The piece eroded by half the tolerance (halfspaces moved inwards, radius reduced); null
    /// when nothing is left. Two pieces' overlap is thicker than the tolerance (contains a ball
    /// of diameter > tolerance) iff their eroded forms meet.
    std::shared_ptr<fcl::CollisionGeometryd> eroded;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity(); ///< piece frame in the body frame
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();  ///< in the body frame
    double sphereRadius = 0;
};

struct FclBody {
    std::string name;
    std::vector<FclPiece> pieces;
};

// 2-D pieces are prisms over z ∈ [−h, h], the same h for every body, so the distance of two
// prisms is the planar distance of their sections and they overlap iff the sections do.
FclPiece makeGeometry(const ConvexPiece& piece, int dims, double halfHeight) {
    FclPiece out;
    if (piece.isBall) {
        if (dims == 3)
            out.geometry = std::make_shared<fcl::Sphered>(piece.radius);
        else
            out.geometry = std::make_shared<fcl::Cylinderd>(piece.radius, 2 * halfHeight);
        out.local.translation() = piece.center;
        out.sphereCenter = piece.center;
        out.sphereRadius = dims == 3 ? piece.radius : std::hypot(piece.radius, halfHeight);
        return out;
    }
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    auto faces = std::make_shared<std::vector<int>>();
    int faceCount = 0;
    if (dims == 2) {
        const int n = static_cast<int>(piece.vertices.size()); // counter-clockwise
        for (const auto& v : piece.vertices)
            vertices->emplace_back(v.x(), v.y(), -halfHeight);
        for (const auto& v : piece.vertices)
            vertices->emplace_back(v.x(), v.y(), halfHeight);
        faces->push_back(n);
        for (int i = n - 1; i >= 0; --i)
            faces->push_back(i);
        faces->push_back(n);
        for (int i = 0; i < n; ++i)
            faces->push_back(n + i);
        for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            faces->insert(faces->end(), {4, i, j, n + j, n + i});
        }
        faceCount = n + 2;
    } else {
        for (const auto& v : piece.vertices)
            vertices->push_back(v);
        for (const auto& t : piece.triangles)
            faces->insert(faces->end(), {3, t[0], t[1], t[2]});
        faceCount = static_cast<int>(piece.triangles.size());
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : *vertices)
        c += v;
    c /= static_cast<double>(vertices->size());
    double r = 0;
    for (const auto& v : *vertices)
        r = std::max(r, (v - c).norm());
    out.sphereCenter = c;
    out.sphereRadius = r;
    out.geometry = std::make_shared<fcl::Convexd>(vertices, faceCount, faces);
    return out;
}

// The piece with every point within `depth` of its boundary removed; nullopt when empty.
std::optional<ConvexPiece> erode(const ConvexPiece& piece, int dims, double depth) {
    ConvexPiece e = piece;
    if (piece.isBall) {
        if (piece.radius <= depth) return std::nullopt;
        e.radius -= depth;
        return e;
    }
    for (auto& h : e.halfspaces)
        h.offset += depth;
    e.vertices.clear();
    e.triangles.clear();
    if (!finishPolytope(e, dims)) return std::nullopt;
    return e;
}

FclPiece makePiece(const ConvexPiece& piece, int dims, double halfHeight, double tolerance) {
    FclPiece out = makeGeometry(piece, dims, halfHeight);
    out.piece = piece;
    if (auto e = erode(piece, dims, tolerance / 2))
        out.eroded = makeGeometry(*e, dims, halfHeight).geometry;
    return out;
}

} // namespace

struct PieceInterferenceChecker::Impl {
    Scene scene; ///< a copy: the checker does not depend on the caller's scene
    double tolerance = 0;
    /// Scenes with design parameters: the checkers of other designs than the scene's own.
    std::unique_ptr<truth::DesignCache<PieceInterferenceChecker>> designs;
    std::vector<FclBody> obstacles;
    std::vector<FclBody> moving;
    std::vector<CollisionPair> pairs;

    int dims = 2;
    double halfHeight = 1;

    // Overlap of two (eroded) pieces: both of FCL's GJK solvers must report it. Each alone is
    // wrong on some inputs: libccd reports collisions of convex prisms that are clearly apart
    // (e.g. 0.2 apart in housing_catch_2d at catch=(3.3339,-5.6633,2.5581)), while FCL's own
    // solver reports pieces that only touch as colliding. Their errors do not coincide on any
    // case seen, and a true overlap deeper than the erosion is reported by both.
    static bool meet(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta,
                     const fcl::CollisionGeometryd& b, const fcl::Transform3d& tb) {
        for (auto solver : {fcl::GST_LIBCCD, fcl::GST_INDEP}) {
            fcl::CollisionRequestd request; // boolean GJK: no contacts, so no EPA
            request.gjk_solver_type = solver;
            fcl::CollisionResultd result;
            fcl::collide(&a, ta, &b, tb, request, result);
            if (!result.isCollision()) return false;
        }
        return true;
    }

    // Largest δ such that the two pieces eroded by δ still meet (the radius of the largest ball
    // inside both), by bisection; only for reports.
    double overlapDepth(const FclPiece& a, const fcl::Transform3d& ta, const FclPiece& b,
                        const fcl::Transform3d& tb) const {
        double lo = tolerance / 2, hi = tolerance / 2;
        for (const ConvexPiece* p : {&a.piece, &b.piece}) {
            if (p->isBall) {
                hi = std::max(hi, p->radius);
                continue;
            }
            for (const auto& u : p->vertices)
                for (const auto& v : p->vertices)
                    hi = std::max(hi, (u - v).norm());
        }
        for (int i = 0; i < 40 && hi - lo > 1e-12 * hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            const auto ea = erode(a.piece, dims, mid), eb = erode(b.piece, dims, mid);
            // Erosion keeps a ball's centre, so the eroded pieces share the pieces' frames.
            const bool still = ea && eb &&
                               meet(*makeGeometry(*ea, dims, halfHeight).geometry, ta,
                                    *makeGeometry(*eb, dims, halfHeight).geometry, tb);
            (still ? lo : hi) = mid;
        }
        return lo;
    }

    struct PairResult {
        bool prohibited = false;
        double distance =
            std::numeric_limits<double>::infinity(); ///< ≥ 0; 0 when touching/overlapping
        double depth = 0;                            ///< prohibited: overlap depth
    };

    PairResult pairResult(const FclBody& a, const Eigen::Isometry3d& ta, const FclBody& b,
                          const Eigen::Isometry3d& tb, bool full) const {
        PairResult r;
        fcl::DistanceRequestd request; // unsigned GJK distance: no EPA
        request.gjk_solver_type = fcl::GST_LIBCCD;
        request.distance_tolerance = 1e-12;
        for (const auto& pa : a.pieces) {
            const Eigen::Vector3d ca = ta * pa.sphereCenter;
            const fcl::Transform3d fa(ta * pa.local);
            for (const auto& pb : b.pieces) {
                const double gap =
                    (ca - tb * pb.sphereCenter).norm() - pa.sphereRadius - pb.sphereRadius;
                if (!full && gap > 2 * tolerance) { // a lower bound: this piece pair is safe
                    r.distance = std::min(r.distance, gap);
                    continue;
                }
                const fcl::Transform3d fb(tb * pb.local);
                if (pa.eroded && pb.eroded && meet(*pa.eroded, fa, *pb.eroded, fb)) {
                    r.prohibited = true;
                    r.distance = 0;
                    if (!full) return r;
                    r.depth = std::max(r.depth, 2 * overlapDepth(pa, fa, pb, fb));
                    continue;
                }
                fcl::DistanceResultd result;
                fcl::distance(pa.geometry.get(), fa, pb.geometry.get(), fb, request, result);
                r.distance = std::min(r.distance, std::max(0.0, result.min_distance));
            }
        }
        return r;
    }

    CheckReport run(const Configuration& q, bool full) const {
        const auto poses = movingPoses(scene, q);
        const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
        CheckReport report;
        bool haveWorst = false;
        double worstKey = std::numeric_limits<double>::infinity();
        for (const auto& pair : pairs) {
            const FclBody& a = moving[pair.a];
            const FclBody& b = pair.bIsObstacle ? obstacles[pair.b] : moving[pair.b];
            const Eigen::Isometry3d& tb = pair.bIsObstacle ? identity : poses[pair.b];
            const PairResult res = pairResult(a, poses[pair.a], b, tb, full);
            PairReport pr;
            pr.a = a.name;
            pr.b = b.name;
            double d = res.distance;
            if (res.prohibited) {
                pr.classification = Classification::Prohibited;
                pr.penetration = res.depth;
                d = -tolerance - res.depth;
            } else if (res.distance <= tolerance) {
                pr.classification = Classification::Contact;
                pr.distance = res.distance;
            } else {
                pr.distance = res.distance;
            }
            if (pr.classification != Classification::Safe) report.colliding.push_back(pr);
            if (!haveWorst || d < worstKey) {
                worstKey = d;
                report.worst = pr;
                haveWorst = true;
            }
            if (!full && pr.classification == Classification::Prohibited) break;
        }
        report.classification = report.worst.classification;
        return report;
    }
};

PieceInterferenceChecker::PieceInterferenceChecker(const Scene& scene, double tolerance)
    : impl_(std::make_unique<Impl>()) {
    impl_->scene = scene;
    impl_->tolerance = tolerance > 0 ? tolerance : 1e-9 * scene.size();
    if (!scene.parameters.empty())
        impl_->designs = std::make_unique<truth::DesignCache<PieceInterferenceChecker>>(
            impl_->scene, impl_->tolerance);
    const double halfHeight = scene.size();
    impl_->dims = scene.dims;
    impl_->halfHeight = halfHeight;
    auto convert = [&](const std::string& name, const std::vector<ConvexPiece>& pieces) {
        FclBody body;
        body.name = name;
        for (const auto& p : pieces)
            body.pieces.push_back(makePiece(p, scene.dims, halfHeight, impl_->tolerance));
        return body;
    };
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
        try {
            impl_->obstacles.push_back(convert(scene.obstacles[i].name, obstaclePieces(scene, i)));
        } catch (const PieceError& e) {
            throw CheckerError("obstacle '" + scene.obstacles[i].name +
                               "': not supported by the checker: " + e.what());
        }
    }
    for (const auto& ref : scene.movingBodies()) {
        const std::string name = scene.movingName(ref);
        try {
            impl_->moving.push_back(convert(name, movingPieces(scene, ref)));
        } catch (const PieceError& e) {
            throw CheckerError("body '" + name + "': not supported by the checker: " + e.what());
        }
    }
    impl_->pairs = collisionPairs(scene);
}

PieceInterferenceChecker::~PieceInterferenceChecker() = default;
PieceInterferenceChecker::PieceInterferenceChecker(PieceInterferenceChecker&&) noexcept = default;
PieceInterferenceChecker&
PieceInterferenceChecker::operator=(PieceInterferenceChecker&&) noexcept = default;

Classification PieceInterferenceChecker::classify(const Configuration& q) const {
    if (!impl_->designs) return impl_->run(q, false).classification;
    const auto [design, dofs] = impl_->designs->at(q);
    return design ? design->classify(dofs) : impl_->run(dofs, false).classification;
}

CheckReport PieceInterferenceChecker::check(const Configuration& q) const {
    if (!impl_->designs) return impl_->run(q, true);
    const auto [design, dofs] = impl_->designs->at(q);
    return design ? design->check(dofs) : impl_->run(dofs, true);
}

double PieceInterferenceChecker::tolerance() const {
    return impl_->tolerance;
}

} // namespace orienteer::mapmakers
