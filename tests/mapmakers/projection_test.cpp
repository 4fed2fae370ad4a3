// The five omnimodel projections (thesis ch. 5) on hand-built omnimodels with analytic oracles:
// discs (contact iff |c1 − c2| = r1 + r2) and a rotating, translating rectangle against a disc.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/kernel/sweep.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <random>
#include <thread>

using namespace orienteer::mapmakers;
using orienteer::kernel::Box;
using orienteer::kernel::Dimension;
using orienteer::kernel::Interval;
using orienteer::kernel::Set;

namespace {

const Dimension X = Dimension::named("x"), Y = Dimension::named("y");

Set disc(double cx, double cy, double r) {
    const Set dx = Set::var(X) - Set::constant(cx), dy = Set::var(Y) - Set::constant(cy);
    return sqrt(dx * dx + dy * dy) - Set::constant(r);
}

Set rect(double hx, double hy) {
    return Set::flat({{X, 1}}, -hx) & Set::flat({{X, -1}}, -hx) & Set::flat({{Y, 1}}, -hy) &
           Set::flat({{Y, -1}}, -hy);
}

/// One case: an omnimodel and the true classification of a configuration.
struct Case {
    std::string name;
    Omnimodel om;
    std::function<Classification(const std::vector<double>&)> truth;
};

/// Obstacle disc (radius R at c) and a nomad disc (radius r) translating in x, y over [-L, L]².
Case discs(double R, double r, double cx, double cy, double L) {
    const Dimension qx = Dimension::named("disc.x"), qy = Dimension::named("disc.y");
    Set nomad = orienteer::kernel::sweepTranslate(disc(0, 0, r), X, qx);
    nomad = orienteer::kernel::sweepTranslate(nomad, Y, qy);
    const Set obstacle = disc(cx, cy, R);
    Box ws{{X, Interval(-L, L)}, {Y, Interval(-L, L)}};
    std::vector<OmniDof> dofs = {{"disc.x", qx, DofType::Translate, -L, L},
                                 {"disc.y", qy, DofType::Translate, -L, L}};
    Omnimodel om({X, Y}, ws, dofs, nomad & obstacle);
    return {"discs", std::move(om), [=](const std::vector<double>& q) {
                const double d = std::hypot(q[0] - cx, q[1] - cy) - (R + r);
                return std::abs(d) < 1e-9 ? Classification::Contact
                       : d < 0            ? Classification::Prohibited
                                          : Classification::Safe;
            }};
}

/// A rectangle (half sides hx, hy) rotating by θ ∈ [-π, π] then translating along x over
/// [-L, L], against a disc of radius R at (0, cy). Pose: p = t + R(θ) p_body.
Case rotatingRect(double hx, double hy, double R, double cy, double L) {
    const Dimension qx = Dimension::named("bar.x"), qt = Dimension::named("bar.theta");
    Set nomad = orienteer::kernel::sweepRotatePlane(rect(hx, hy), X, Y, qt);
    nomad = orienteer::kernel::sweepTranslate(nomad, X, qx);
    const double W = L + std::hypot(hx, hy);
    Box ws{{X, Interval(-W, W)}, {Y, Interval(-W, W)}};
    std::vector<OmniDof> dofs = {{"bar.x", qx, DofType::Translate, -L, L},
                                 {"bar.theta", qt, DofType::Rotate, -M_PI, M_PI}};
    Omnimodel om({X, Y}, ws, dofs, nomad & disc(0, cy, R));
    return {"rotating rectangle", std::move(om), [=](const std::vector<double>& q) {
                // The disc centre in the bar's frame: R(−θ)(c − t).
                const double px = 0 - q[0], py = cy, c = std::cos(q[1]), s = std::sin(q[1]);
                const double bx = c * px + s * py, by = -s * px + c * py;
                const double ex = std::max(std::abs(bx) - hx, 0.0),
                             ey = std::max(std::abs(by) - hy, 0.0);
                double d;
                if (ex == 0 && ey == 0) // centre inside: negative distance to the boundary
                    d = -std::min(hx - std::abs(bx), hy - std::abs(by)) - R;
                else
                    d = std::hypot(ex, ey) - R;
                return std::abs(d) < 1e-9 ? Classification::Contact
                       : d < 0            ? Classification::Prohibited
                                          : Classification::Safe;
            }};
}

/// A nomad disc (radius r) translating over [-L, L]² among five obstacle discs: a tape long
/// enough that the engine prunes it as it divides.
Case discField(double r, double L) {
    const Dimension qx = Dimension::named("disc.x"), qy = Dimension::named("disc.y");
    Set nomad = orienteer::kernel::sweepTranslate(disc(0, 0, r), X, qx);
    nomad = orienteer::kernel::sweepTranslate(nomad, Y, qy);
    const std::vector<std::array<double, 3>> obstacles = {
        {0, 0, 1.5}, {4, 3, 1}, {-4, 2.5, 2}, {3.5, -4, 1.2}, {-3, -4.5, 0.8}};
    std::vector<Set> parts;
    for (const auto& o : obstacles)
        parts.push_back(disc(o[0], o[1], o[2]));
    Box ws{{X, Interval(-L, L)}, {Y, Interval(-L, L)}};
    std::vector<OmniDof> dofs = {{"disc.x", qx, DofType::Translate, -L, L},
                                 {"disc.y", qy, DofType::Translate, -L, L}};
    Omnimodel om({X, Y}, ws, dofs, nomad & Set::unite(parts));
    return {"disc field", std::move(om), [=](const std::vector<double>& q) {
                double d = 1e300;
                for (const auto& o : obstacles)
                    d = std::min(d, std::hypot(q[0] - o[0], q[1] - o[1]) - (o[2] + r));
                return std::abs(d) < 1e-9 ? Classification::Contact
                       : d < 0            ? Classification::Prohibited
                                          : Classification::Safe;
            }};
}

std::vector<ProjectionMethod> conservativeMethods() {
    return {ProjectionMethod::CollDetBox, ProjectionMethod::CollDetBSD,
            ProjectionMethod::IsotropicBSD, ProjectionMethod::LCollDetBSD};
}

std::unique_ptr<CellTree> build(const Omnimodel& om, ProjectionMethod m, int depth,
                                unsigned threads = 1, bool merge = true) {
    ProjectionOptions o;
    o.method = m;
    o.depth = depth;
    o.threads = threads;
    o.merge = merge;
    return project(om, o);
}

struct Agreement {
    int wrongSafe = 0, wrongProhibited = 0, safe = 0, prohibited = 0, contact = 0;
};

Agreement compare(const CellTree& map, const Case& c, int samples, unsigned seed) {
    std::mt19937_64 rng(seed);
    Agreement a;
    std::vector<double> q(c.om.dofs().size());
    for (int i = 0; i < samples; ++i) {
        for (std::size_t k = 0; k < q.size(); ++k)
            q[k] =
                std::uniform_real_distribution<double>(c.om.dofs()[k].lo, c.om.dofs()[k].hi)(rng);
        const Classification m = map.classify(q), t = c.truth(q);
        if (m == Classification::Safe) {
            ++a.safe;
            a.wrongSafe += t != Classification::Safe;
        } else if (m == Classification::Prohibited) {
            ++a.prohibited;
            a.wrongProhibited += t != Classification::Prohibited;
        } else {
            ++a.contact;
        }
    }
    return a;
}

std::vector<Case> cases() {
    std::vector<Case> v;
    v.push_back(discs(2.0, 1.5, 0.3, -0.2, 8.0));
    v.push_back(rotatingRect(3.0, 0.5, 1.0, 1.7, 6.0));
    v.push_back(discField(0.7, 7.0));
    return v;
}

} // namespace

TEST(Projection, ConservativeMethodsNeverGiveAWrongSafeOrProhibitedAnswer) {
    for (const Case& c : cases()) {
        for (ProjectionMethod m : conservativeMethods()) {
            const auto map = build(c.om, m, 6, 2);
            EXPECT_TRUE(map->conservative());
            const Agreement a = compare(*map, c, 100000, 7);
            EXPECT_EQ(a.wrongSafe, 0) << c.name << " " << methodName(m);
            EXPECT_EQ(a.wrongProhibited, 0) << c.name << " " << methodName(m);
            // A map that says "contact" everywhere would pass the checks above: demand content.
            EXPECT_GT(a.safe, 10000) << c.name << " " << methodName(m);
            EXPECT_GT(a.prohibited, 3000) << c.name << " " << methodName(m);
        }
    }
}

TEST(Projection, MergedMapsOfTheFourConservativeMethodsAreIdentical) {
    // Thesis Figure 5.9: different routes, the same map once cells are merged.
    for (const Case& c : cases()) {
        const auto reference = build(c.om, ProjectionMethod::CollDetBSD, 6);
        for (ProjectionMethod m : conservativeMethods()) {
            const auto map = build(c.om, m, 6);
            EXPECT_TRUE(map->sameCells(*reference)) << c.name << " " << methodName(m);
            EXPECT_EQ(map->leafCount(), reference->leafCount()) << c.name << " " << methodName(m);
        }
    }
}

TEST(Projection, UnmergedGridIsTheCompleteTreeAndMergesToTheBsdMap) {
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    const auto grid = build(c.om, ProjectionMethod::CollDetBox, 5, 1, false);
    EXPECT_EQ(grid->leafCount(), 1024u); // 2^5 × 2^5 cells
    EXPECT_TRUE(grid->merged().sameCells(*build(c.om, ProjectionMethod::CollDetBSD, 5)));
    const auto bsd = build(c.om, ProjectionMethod::CollDetBSD, 5, 1, false);
    EXPECT_LT(bsd->leafCount(), grid->leafCount());
    EXPECT_TRUE(bsd->merged().sameCells(grid->merged()));
}

TEST(Projection, CollDetPointHasAThinnerContactLayerThanCollDetBox) {
    // Thesis Figure 5.6 and §5.6.2.
    for (const Case& c : cases()) {
        const auto point = build(c.om, ProjectionMethod::CollDetPoint, 6);
        const auto box = build(c.om, ProjectionMethod::CollDetBox, 6);
        EXPECT_FALSE(point->conservative());
        const double pc = point->volumeFraction(CellTree::Kind::Contact);
        const double bc = box->volumeFraction(CellTree::Kind::Contact);
        EXPECT_LT(pc, bc) << c.name;
        // Its answers are still mostly right: the centre of each cell was tested exactly.
        const Agreement a = compare(*point, c, 10000, 11);
        EXPECT_LT(a.wrongSafe + a.wrongProhibited, 10000 * bc) << c.name;
    }
}

TEST(Projection, ContactShrinksAsDepthGrows) {
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    double previous = 1.0;
    for (int depth = 3; depth <= 7; ++depth) {
        const double f = build(c.om, ProjectionMethod::LCollDetBSD, depth)
                             ->volumeFraction(CellTree::Kind::Contact);
        EXPECT_LT(f, previous) << "depth " << depth;
        previous = f;
    }
}

TEST(Projection, ParallelBuildsEqualSingleThreadedBuilds) {
    for (const Case& c : cases())
        for (ProjectionMethod m : {ProjectionMethod::CollDetPoint, ProjectionMethod::CollDetBox,
                                   ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD,
                                   ProjectionMethod::LCollDetBSD}) {
            const auto one = build(c.om, m, 5, 1, false);
            const auto two = build(c.om, m, 5, 2, false);
            EXPECT_TRUE(one->sameCells(*two)) << c.name << " " << methodName(m);
        }
}

TEST(Projection, ProgressIsMonotoneAndEndsAtOne) {
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    for (ProjectionMethod m : {ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD}) {
        std::vector<double> seen;
        ProjectionOptions o;
        o.method = m;
        o.depth = 6;
        o.threads = 2;
        o.progress = [&](double f) { seen.push_back(f); };
        project(c.om, o);
        ASSERT_FALSE(seen.empty());
        EXPECT_DOUBLE_EQ(seen.back(), 1.0);
        for (std::size_t i = 1; i < seen.size(); ++i)
            EXPECT_GE(seen[i], seen[i - 1]);
        EXPECT_GT(seen.size(), 3u) << methodName(m);
    }
}

TEST(Projection, CancelledBuildStopsPromptlyWithoutAMap) {
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    for (ProjectionMethod m : {ProjectionMethod::CollDetBox, ProjectionMethod::IsotropicBSD,
                               ProjectionMethod::LCollDetBSD}) {
        std::atomic<bool> cancel{false};
        std::atomic<double> lastProgress{0};
        ProjectionOptions o;
        o.method = m;
        o.depth = 12; // minutes of work
        o.threads = 2;
        o.cancel = &cancel;
        o.progress = [&](double f) { lastProgress = f; };
        std::thread canceller([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            cancel = true;
        });
        EXPECT_THROW(project(c.om, o), orienteer::kernel::Cancelled) << methodName(m);
        canceller.join();
        EXPECT_LT(lastProgress.load(), 0.5) << methodName(m);
    }
}

TEST(Projection, BadDepthsAreRefusedWithAClearError) {
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    ProjectionOptions o;
    o.depth = 31;
    try {
        project(c.om, o);
        FAIL() << "depth 31 accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--depth"), std::string::npos) << e.what();
    }
    o.depth = 4;
    o.dofDepths = {1, 2, 3};
    EXPECT_THROW(project(c.om, o), std::invalid_argument);
}

TEST(Projection, DefaultWorkspaceResolutionMatchesTheTranslationalCResolution) {
    // §5.12.3: workspace side = translational C side. C range 16 at depth 6 → 0.25;
    // workspace extent 16 → workspace depth 6.
    const Case c = discs(2.0, 1.5, 0.3, -0.2, 8.0);
    ProjectionOptions o;
    o.depth = 6;
    const Resolution r = resolveResolution(c.om, o);
    EXPECT_EQ(r.workspaceDepth, 6);
    EXPECT_DOUBLE_EQ(r.workspaceSide, 0.25);
    EXPECT_DOUBLE_EQ(r.dofSides[0], 0.25);
    EXPECT_EQ(projectionMethodFromName("L-collDetBSD"), ProjectionMethod::LCollDetBSD);
    EXPECT_FALSE(projectionMethodFromName("analytic"));
}
