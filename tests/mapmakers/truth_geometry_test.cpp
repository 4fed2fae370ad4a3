// The ground-truth checker's own geometry on random cases against brute force: ear clipping
// and convex merging of simple polygons (area, and which side of the polygon random points lie
// by the crossing number), and the separating-axis test and exact distances of placed convex
// polytopes (edge clipping against the other polytope; densely sampled boundaries).
#include "orienteer/mapmakers/truth/convex_cell.hpp"
#include "orienteer/mapmakers/truth/polygon_triangulation.hpp"
#include "orienteer/mapmakers/truth/separating_axis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace orienteer::mapmakers::truth;
using Vec = Eigen::Vector3d;

namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A random simple polygon: star-shaped about the origin (strictly increasing angles, no gap of
// half a turn, so the origin sees every edge), with straight corners inserted now and then, in
// random winding.
std::vector<Vec> randomPolygon(std::mt19937& rng) {
    const int n = std::uniform_int_distribution<int>(3, 24)(rng);
    std::vector<double> angles;
    for (bool ok = false; !ok;) {
        angles.clear();
        for (int i = 0; i < n; ++i)
            angles.push_back(uniform(rng, 0, 2 * std::numbers::pi));
        std::sort(angles.begin(), angles.end());
        ok = angles.front() + 2 * std::numbers::pi - angles.back() < std::numbers::pi;
        for (int i = 1; i < n; ++i)
            ok = ok && angles[i] - angles[i - 1] < std::numbers::pi;
    }
    std::vector<Vec> p;
    for (int i = 0; i < n; ++i) {
        const double r = uniform(rng, 0.2, 1);
        p.emplace_back(r * std::cos(angles[i]), r * std::sin(angles[i]), 0);
        if (i > 0 && uniform(rng, 0, 1) < 0.15) // a straight corner on the edge just made
            p.insert(p.end() - 1, 0.5 * (p[p.size() - 2] + p.back()));
    }
    if (uniform(rng, 0, 1) < 0.5) std::reverse(p.begin(), p.end());
    return p;
}

// A comb: a spine along y = 0 with teeth up; far from star-shaped.
std::vector<Vec> comb(int teeth) {
    std::vector<Vec> p{{0, 0, 0}, {2.0 * teeth, 0, 0}};
    for (int t = teeth - 1; t >= 0; --t) {
        p.emplace_back(2.0 * t + 1, 1, 0);
        p.emplace_back(2.0 * t + 1, 3, 0);
        p.emplace_back(2.0 * t + 0.5, 3, 0);
        p.emplace_back(2.0 * t + 0.5, 1, 0);
    }
    p.back() = {0, 1, 0};
    return p;
}

double cross2(const Vec& o, const Vec& a, const Vec& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segmentDistance2d(const Vec& p, const Vec& a, const Vec& b) {
    const Vec ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

// Crossing number: p inside the polygon (p not on its boundary).
bool insidePolygon(const Vec& p, const std::vector<Vec>& poly) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec &a = poly[i], &b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

// Every ring covers the polygon exactly once: random points inside the polygon lie in exactly
// one ring, points outside in none (points near a boundary or a cut are skipped).
void expectExactCover(const std::vector<Vec>& poly, const std::vector<std::vector<int>>& rings,
                      std::mt19937& rng) {
    Eigen::AlignedBox3d box;
    for (const auto& v : poly)
        box.extend(v);
    int inside = 0;
    for (int s = 0; s < 400; ++s) {
        const Vec p(uniform(rng, box.min().x(), box.max().x()),
                    uniform(rng, box.min().y(), box.max().y()), 0);
        bool nearCut = false;
        int count = 0;
        for (const auto& ring : rings) {
            bool in = true;
            for (std::size_t k = 0; k < ring.size(); ++k) {
                const Vec &a = poly[ring[k]], &b = poly[ring[(k + 1) % ring.size()]];
                nearCut = nearCut || segmentDistance2d(p, a, b) < 1e-9;
                in = in && cross2(a, b, p) >= 0;
            }
            count += in;
        }
        if (nearCut) continue;
        const bool truth = insidePolygon(p, poly);
        inside += truth;
        ASSERT_EQ(count, truth ? 1 : 0) << "at (" << p.x() << ", " << p.y() << ")";
    }
    EXPECT_GT(inside, 0);
}

double ringArea2(const std::vector<Vec>& poly, const std::vector<int>& ring) {
    std::vector<Vec> pts;
    for (int i : ring)
        pts.push_back(poly[i]);
    return signedArea2(pts);
}

} // namespace

TEST(TruthPolygons, EarClippingCoversRandomSimplePolygonsExactly) {
    std::mt19937 rng(12);
    for (int c = 0; c < 300; ++c) {
        const std::vector<Vec> poly = c == 0 ? comb(6) : randomPolygon(rng);
        SCOPED_TRACE("polygon " + std::to_string(c) + " with " + std::to_string(poly.size()) +
                     " corners");
        const auto triangles = earClip(poly);
        EXPECT_LE(triangles.size(), poly.size() - 2);
        std::vector<std::vector<int>> rings;
        double area = 0;
        for (const auto& t : triangles) {
            rings.push_back({t[0], t[1], t[2]});
            const double a = ringArea2(poly, rings.back());
            EXPECT_GT(a, 0) << "every triangle counter-clockwise and not flat";
            area += a;
        }
        EXPECT_NEAR(area, std::abs(signedArea2(poly)), 1e-12 * poly.size());
        expectExactCover(poly, rings, rng);
    }
}

TEST(TruthPolygons, MergedPiecesAreConvexAndCoverExactly) {
    std::mt19937 rng(13);
    std::size_t pieces = 0, triangles = 0;
    for (int c = 0; c < 300; ++c) {
        const std::vector<Vec> poly = c == 0 ? comb(6) : randomPolygon(rng);
        SCOPED_TRACE("polygon " + std::to_string(c));
        const auto rings = convexPolygonPieces(poly);
        for (const auto& ring : rings)
            for (std::size_t k = 0; k < ring.size(); ++k)
                EXPECT_GE(cross2(poly[ring[k]], poly[ring[(k + 1) % ring.size()]],
                                 poly[ring[(k + 2) % ring.size()]]),
                          0)
                    << "piece not convex";
        expectExactCover(poly, rings, rng);
        pieces += rings.size();
        triangles += earClip(poly).size();
    }
    EXPECT_LT(pieces, triangles); // merging does merge
}

TEST(TruthPolygons, ConvexPolygonIsOnePiece) {
    std::vector<Vec> hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.emplace_back(std::cos(i * std::numbers::pi / 3), std::sin(i * std::numbers::pi / 3),
                             0);
    EXPECT_EQ(convexPolygonPieces(hexagon).size(), 1u);
    std::reverse(hexagon.begin(), hexagon.end());
    EXPECT_EQ(convexPolygonPieces(hexagon).size(), 1u);
}

namespace {

ConvexCell randomPolytope(std::mt19937& rng, int dims) {
    for (;;) {
        std::vector<Vec> pts;
        const int n = std::uniform_int_distribution<int>(dims + 1, 12)(rng);
        for (int i = 0; i < n; ++i)
            pts.emplace_back(uniform(rng, -1, 1), uniform(rng, -1, 1),
                             dims == 3 ? uniform(rng, -1, 1) : 0);
        if (auto c = cellFromPoints(pts, dims)) return *c;
    }
}

Eigen::Isometry3d randomPose(std::mt19937& rng, int dims) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (dims == 2) {
        t.linear() = Eigen::AngleAxisd(uniform(rng, -4, 4), Vec::UnitZ()).toRotationMatrix();
        t.translation() = Vec(uniform(rng, -2, 2), uniform(rng, -2, 2), 0);
    } else {
        const Vec axis = Vec(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        t.linear() = Eigen::AngleAxisd(uniform(rng, -4, 4), axis.normalized()).toRotationMatrix();
        t.translation() = Vec(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    }
    return t;
}

std::vector<std::pair<int, int>> edgesOf(const ConvexCell& c, int dims) {
    if (dims == 3) return c.edges;
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < static_cast<int>(c.vertices.size()); ++i)
        out.emplace_back(i, (i + 1) % static_cast<int>(c.vertices.size()));
    return out;
}

// Does the segment pq meet the closed placed polytope? (Cyrus–Beck clipping.)
bool segmentMeets(const Vec& p, const Vec& q, const ConvexCell& c, const Eigen::Isometry3d& t) {
    double lo = 0, hi = 1;
    for (const auto& h : c.planes) {
        const Vec n = t.linear() * h.normal;
        const double off = h.offset - n.dot(t.translation());
        const double fp = n.dot(p) + off, fq = n.dot(q) + off;
        if (fp > 0 && fq > 0) return false;
        if (fp > 0) lo = std::max(lo, fp / (fp - fq));
        if (fq > 0) hi = std::min(hi, fp / (fp - fq));
    }
    return lo <= hi;
}

// Two closed convex polytopes meet iff an edge of one meets the other (which covers a vertex
// of one inside the other: its edges meet the other too).
bool bruteMeet(const ConvexCell& a, const Eigen::Isometry3d& ta, const ConvexCell& b,
               const Eigen::Isometry3d& tb, int dims) {
    for (int pass = 0; pass < 2; ++pass) {
        const ConvexCell& p = pass == 0 ? a : b;
        const ConvexCell& q = pass == 0 ? b : a;
        const Eigen::Isometry3d& tp = pass == 0 ? ta : tb;
        const Eigen::Isometry3d& tq = pass == 0 ? tb : ta;
        for (const auto& [i, j] : edgesOf(p, dims))
            if (segmentMeets(tp * p.vertices[i], tp * p.vertices[j], q, tq)) return true;
    }
    return false;
}

// Boundary points of a placed polytope: n steps along each edge (2-D) or a barycentric grid of
// each triangle (3-D); `pitch` gets the largest spacing.
std::vector<Vec> boundarySamples(const ConvexCell& c, const Eigen::Isometry3d& t, int dims, int n,
                                 double& pitch) {
    std::vector<Vec> out;
    pitch = 0;
    if (dims == 2) {
        for (const auto& [i, j] : edgesOf(c, dims)) {
            const Vec a = t * c.vertices[i], b = t * c.vertices[j];
            pitch = std::max(pitch, (b - a).norm() / n);
            for (int k = 0; k < n; ++k)
                out.push_back(a + (b - a) * (double(k) / n));
        }
        return out;
    }
    for (const auto& tri : c.triangles) {
        const Vec a = t * c.vertices[tri[0]], b = t * c.vertices[tri[1]],
                  d = t * c.vertices[tri[2]];
        pitch = std::max({pitch, (b - a).norm() / n, (d - a).norm() / n, (d - b).norm() / n});
        for (int u = 0; u <= n; ++u)
            for (int v = 0; u + v <= n; ++v)
                out.push_back(a + (b - a) * (double(u) / n) + (d - a) * (double(v) / n));
    }
    return out;
}

} // namespace

TEST(TruthSeparatingAxis, AgreesWithEdgeClippingOnRandomPolytopes) {
    for (int dims : {2, 3}) {
        std::mt19937 rng(dims == 2 ? 21 : 31);
        int meet = 0, apart = 0;
        for (int c = 0; c < 3000; ++c) {
            const ConvexCell a = randomPolytope(rng, dims), b = randomPolytope(rng, dims);
            const Eigen::Isometry3d ta = randomPose(rng, dims), tb = randomPose(rng, dims);
            const double s = satSeparation(a, ta, b, tb, dims);
            if (std::abs(s) < 1e-9) continue; // touching: either answer is right
            const bool brute = bruteMeet(a, ta, b, tb, dims);
            ASSERT_EQ(s < 0, brute) << dims << "-D case " << c << ": separation " << s;
            (brute ? meet : apart) += 1;
            EXPECT_EQ(exactGap(a, ta, b, tb, dims) < 0, brute);
        }
        EXPECT_GT(meet, 200) << dims << "-D";
        EXPECT_GT(apart, 200) << dims << "-D";
    }
}

TEST(TruthSeparatingAxis, DistanceOfApartPolytopesMatchesSampledBoundaries) {
    for (int dims : {2, 3}) {
        std::mt19937 rng(dims == 2 ? 22 : 32);
        int tested = 0;
        while (tested < (dims == 2 ? 60 : 20)) {
            const ConvexCell a = randomPolytope(rng, dims), b = randomPolytope(rng, dims);
            const Eigen::Isometry3d ta = randomPose(rng, dims), tb = randomPose(rng, dims);
            const double s = satSeparation(a, ta, b, tb, dims);
            if (s <= 1e-6) continue;
            const double d = exactGap(a, ta, b, tb, dims);
            double pa = 0, pb = 0;
            const int n = dims == 2 ? 100 : 14;
            const auto sa = boundarySamples(a, ta, dims, n, pa);
            const auto sb = boundarySamples(b, tb, dims, n, pb);
            double brute = std::numeric_limits<double>::infinity();
            for (const auto& p : sa)
                for (const auto& q : sb)
                    brute = std::min(brute, (p - q).norm());
            EXPECT_GE(d, s - 1e-12) << "the separating axis bounds the distance from below";
            EXPECT_LE(d, brute + 1e-12);
            EXPECT_GE(d, brute - pa - pb);
            ++tested;
        }
    }
}

TEST(TruthCells, ErosionAndHalfspaceIntersection) {
    // The cube [-1,1]³ from its six planes, eroded by 0.25: the cube [-0.75,0.75]³.
    std::vector<Plane> planes;
    for (int k = 0; k < 3; ++k) {
        planes.push_back({Vec::Unit(k), -1});
        planes.push_back({-Vec::Unit(k), -1});
    }
    planes.push_back({Vec(1, 1, 1).normalized(), -10}); // redundant, far away
    const auto cube = cellFromPlanes(planes, 3);
    ASSERT_TRUE(cube);
    EXPECT_EQ(cube->vertices.size(), 8u);
    EXPECT_EQ(cube->planes.size(), 6u);
    EXPECT_EQ(cube->edges.size(), 12u);
    EXPECT_EQ(cube->triangles.size(), 12u);
    const auto inner = erodedCell(*cube, 3, 0.25);
    ASSERT_TRUE(inner);
    for (const auto& v : inner->vertices)
        EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 0.75, 1e-12);
    EXPECT_FALSE(erodedCell(*cube, 3, 1.0)); // nothing with an interior is left
    // A thin slab has no interior.
    std::vector<Plane> slab{
        {Vec::UnitX(), 0}, {-Vec::UnitX(), -1e-14}, {Vec::UnitY(), -1}, {-Vec::UnitY(), -1}};
    EXPECT_FALSE(cellFromPlanes(slab, 2));
}
