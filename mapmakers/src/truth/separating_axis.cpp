#include "orienteer/mapmakers/truth/separating_axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orienteer::mapmakers::truth {

namespace {

using Vec = Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Vec> placed(const ConvexCell& c, const Eigen::Isometry3d& t) {
    std::vector<Vec> out;
    out.reserve(c.vertices.size());
    for (const auto& v : c.vertices)
        out.push_back(t * v);
    return out;
}

// Gap between the projections of two point sets on the unit axis u.
double gapAlong(const Vec& u, const std::vector<Vec>& a, const std::vector<Vec>& b) {
    double loA = kInf, hiA = -kInf, loB = kInf, hiB = -kInf;
    for (const auto& p : a) {
        const double s = u.dot(p);
        loA = std::min(loA, s);
        hiA = std::max(hiA, s);
    }
    for (const auto& p : b) {
        const double s = u.dot(p);
        loB = std::min(loB, s);
        hiB = std::max(hiB, s);
    }
    return std::max(loB - hiA, loA - hiB);
}

Vec closestOnSegment(const Vec& p, const Vec& a, const Vec& b) {
    const Vec ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 == 0) return a;
    return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5).
Vec closestOnTriangle(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
    const Vec ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Distance of segments p1q1 and p2q2 (Ericson §5.1.9).
double segmentDistance(const Vec& p1, const Vec& q1, const Vec& p2, const Vec& q2) {
    const Vec d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    if (a == 0 && e == 0) return r.norm();
    if (a == 0) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e == 0) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// Signed distance of world point p to the placed polytope: > 0 outside (exact distance),
// ≤ 0 inside (the largest facet value, minus the depth below the nearest facet).
double pointGap(const Vec& p, const ConvexCell& c, const std::vector<Vec>& world,
                const Eigen::Isometry3d& t, int dims) {
    const Vec local = t.inverse() * p;
    double inside = -kInf;
    for (const auto& h : c.planes)
        inside = std::max(inside, h.eval(local));
    if (inside <= 0) return inside;
    double d = kInf;
    if (dims == 2) {
        const std::size_t n = world.size();
        for (std::size_t i = 0; i < n; ++i)
            d = std::min(d, (p - closestOnSegment(p, world[i], world[(i + 1) % n])).norm());
    } else {
        for (const auto& tri : c.triangles)
            d = std::min(
                d, (p - closestOnTriangle(p, world[tri[0]], world[tri[1]], world[tri[2]])).norm());
    }
    return d;
}

// Distance of two disjoint placed polytopes: the least distance over closest-feature pairs
// (vertex–edge both ways in 2-D; vertex–triangle both ways and edge–edge in 3-D).
double featureDistance(const ConvexCell& a, const std::vector<Vec>& wa, const ConvexCell& b,
                       const std::vector<Vec>& wb, int dims) {
    double d = kInf;
    if (dims == 2) {
        for (int pass = 0; pass < 2; ++pass) {
            const auto& p = pass == 0 ? wa : wb;
            const auto& q = pass == 0 ? wb : wa;
            for (const auto& v : p)
                for (std::size_t i = 0; i < q.size(); ++i)
                    d = std::min(d, (v - closestOnSegment(v, q[i], q[(i + 1) % q.size()])).norm());
        }
        return d;
    }
    for (int pass = 0; pass < 2; ++pass) {
        const auto& p = pass == 0 ? wa : wb;
        const auto& q = pass == 0 ? wb : wa;
        const ConvexCell& qc = pass == 0 ? b : a;
        for (const auto& v : p)
            for (const auto& tri : qc.triangles)
                d = std::min(d, (v - closestOnTriangle(v, q[tri[0]], q[tri[1]], q[tri[2]])).norm());
    }
    for (const auto& [i, j] : a.edges)
        for (const auto& [k, l] : b.edges)
            d = std::min(d, segmentDistance(wa[i], wa[j], wb[k], wb[l]));
    return d;
}

} // namespace

double satSeparation(const ConvexCell& a, const Eigen::Isometry3d& ta, const ConvexCell& b,
                     const Eigen::Isometry3d& tb, int dims) {
    const std::vector<Vec> wa = placed(a, ta), wb = placed(b, tb);
    double best = -kInf;
    for (const auto& h : a.planes)
        best = std::max(best, gapAlong(ta.linear() * h.normal, wa, wb));
    for (const auto& h : b.planes)
        best = std::max(best, gapAlong(tb.linear() * h.normal, wa, wb));
    if (dims == 3)
        for (const auto& [i, j] : a.edges) {
            const Vec ea = wa[j] - wa[i];
            for (const auto& [k, l] : b.edges) {
                const Vec eb = wb[l] - wb[k];
                const Vec axis = ea.cross(eb);
                // Parallel edges give no axis of their own: a plane through both contains a
                // face normal's direction, which is already tried.
                if (axis.norm() <= 1e-12 * ea.norm() * eb.norm()) continue;
                best = std::max(best, gapAlong(axis.normalized(), wa, wb));
            }
        }
    return best;
}

double exactGap(const ConvexCell& a, const Eigen::Isometry3d& ta, const ConvexCell& b,
                const Eigen::Isometry3d& tb, int dims) {
    if (a.isBall && b.isBall) return (ta * a.center - tb * b.center).norm() - a.radius - b.radius;
    if (a.isBall || b.isBall) {
        const ConvexCell& ball = a.isBall ? a : b;
        const ConvexCell& poly = a.isBall ? b : a;
        const Eigen::Isometry3d& tBall = a.isBall ? ta : tb;
        const Eigen::Isometry3d& tPoly = a.isBall ? tb : ta;
        return pointGap(tBall * ball.center, poly, placed(poly, tPoly), tPoly, dims) - ball.radius;
    }
    const double s = satSeparation(a, ta, b, tb, dims);
    if (s <= 0) return s;
    return featureDistance(a, placed(a, ta), b, placed(b, tb), dims);
}

namespace {

// Some facet of `a` has all of `b` beyond it by more than margin; the facets are moved into b's
// frame by aInB.
bool beyondAFacetOf(const ConvexCell& a, const ConvexCell& b, const Eigen::Isometry3d& aInB,
                    double margin) {
    if (a.isBall) return false;
    for (const auto& facet : a.planes) {
        const Plane h = facet.moved(aInB);
        if (b.isBall) {
            if (h.eval(b.center) > margin + b.radius) return true;
            continue;
        }
        bool all = true;
        for (std::size_t i = 0; i < b.vertices.size() && all; ++i)
            all = h.eval(b.vertices[i]) > margin;
        if (all) return true;
    }
    return false;
}

} // namespace

bool apartByFacets(const ConvexCell& a, const ConvexCell& b, const Eigen::Isometry3d& bInA,
                   double margin) {
    return beyondAFacetOf(b, a, bInA, margin) || beyondAFacetOf(a, b, bInA.inverse(), margin);
}

} // namespace orienteer::mapmakers::truth
