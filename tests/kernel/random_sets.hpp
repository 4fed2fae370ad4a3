#pragma once
// Seeded random sets for kernel property tests and benchmarks.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

#include <random>
#include <string>
#include <vector>

namespace orienteer::test {

using kernel::Box;
using kernel::Dimension;
using kernel::Interval;
using kernel::Point;
using kernel::Set;

inline std::vector<Dimension> testDimensions(std::size_t n) {
    std::vector<Dimension> dims;
    for (std::size_t i = 0; i < n; ++i)
        dims.push_back(Dimension::named("rd" + std::to_string(i)));
    return dims;
}

class RandomSets {
  public:
    RandomSets(std::uint64_t seed, std::vector<Dimension> dims)
        : rng_(seed), dims_(std::move(dims)) {}

    std::mt19937_64& rng() { return rng_; }
    const std::vector<Dimension>& dims() const { return dims_; }

    double uniform(double lo, double hi) { return std::uniform_real_distribution(lo, hi)(rng_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution(lo, hi)(rng_); }

    /// A flat over a random subset of the dimensions, its plane within `spread` of the origin.
    Set flat(double spread = 1.0) {
        std::vector<kernel::FlatTerm> terms;
        for (Dimension d : dims_)
            if (terms.empty() || integer(0, 2) == 0) terms.push_back({d, uniform(-1, 1)});
        if (terms.size() == 1 && terms[0].coefficient == 0) terms[0].coefficient = 1;
        return Set::flat(terms, uniform(-spread, spread));
    }

    /// General random CSG with arithmetic (sin, pow, ssqrt, abs, division, arithmetic above
    /// booleans, §3.4.5) of roughly 2^depth leaves.
    Set csg(int depth) {
        if (depth == 0 || integer(0, 9) == 0) return integer(0, 7) == 0 ? Set::var(pick()) : flat();
        int kind = integer(0, 15);
        switch (kind) {
        case 0:
            return !csg(depth - 1);
        case 1:
            return difference(csg(depth - 1), csg(depth - 1));
        case 2:
            return abs(csg(depth - 1));
        case 3:
            return sin(csg(depth - 1));
        case 4:
            return cos(csg(depth - 1)) - Set::constant(uniform(-1, 1));
        case 5:
            return pow(csg(depth - 1), static_cast<unsigned>(integer(2, 5))) -
                   Set::constant(uniform(0, 1));
        case 6:
            return ssqrt(csg(depth - 1));
        case 7:
            return csg(depth - 1) * csg(depth - 1);
        case 8:
            return csg(depth - 1) / (pow(csg(depth - 1), 2) + Set::constant(uniform(0, 1)));
        case 9:
            return csg(depth - 1) + csg(depth - 1) * Set::constant(uniform(-2, 2));
        case 10:
            return sqrt(abs(csg(depth - 1)) + Set::constant(0.1));
        case 11:
            return csg(depth - 1) / csg(depth - 1); // may divide by zero: intervals cope
        case 12:
        case 13:
            return csg(depth - 1) | csg(depth - 1);
        default:
            return csg(depth - 1) & csg(depth - 1);
        }
    }

    /// C-space-obstacle-like set: a union of `blobs` small bounded convex cells around random
    /// centres in [-1,1]^n, each the intersection of 2n axis-aligned faces at distance
    /// radius·[0.5,1.5] from its centre and `facets` more flats with random normals at the same
    /// kind of distance (so 2n + facets flats a cell); the centres are appended to `centres`.
    Set obstacles(int blobs, int facets, double radius, std::vector<Point>* centres = nullptr) {
        std::vector<Set> cells;
        for (int i = 0; i < blobs; ++i) {
            std::vector<double> centre;
            for (std::size_t k = 0; k < dims_.size(); ++k)
                centre.push_back(uniform(-1, 1));
            if (centres) {
                Point c;
                for (std::size_t k = 0; k < dims_.size(); ++k)
                    c.set(dims_[k], centre[k]);
                centres->push_back(c);
            }
            std::vector<Set> faces;
            for (std::size_t k = 0; k < dims_.size(); ++k) {
                // ±(p_k - c_k) - r <= 0: bounded in every dimension
                faces.push_back(
                    Set::flat({{dims_[k], 1.0}}, -centre[k] - radius * uniform(0.5, 1.5)));
                faces.push_back(
                    Set::flat({{dims_[k], -1.0}}, centre[k] - radius * uniform(0.5, 1.5)));
            }
            for (int f = 0; f < facets; ++f) {
                std::vector<kernel::FlatTerm> terms;
                double norm = 0, dot = 0;
                std::vector<double> n(dims_.size());
                for (double& v : n) {
                    v = std::normal_distribution<double>(0, 1)(rng_);
                    norm += v * v;
                }
                norm = std::sqrt(norm);
                for (std::size_t k = 0; k < dims_.size(); ++k) {
                    n[k] /= norm;
                    dot += n[k] * centre[k];
                    terms.push_back({dims_[k], n[k]});
                }
                // n·(p - c) - r <= 0
                faces.push_back(Set::flat(terms, -dot - radius * uniform(0.5, 1.5)));
            }
            cells.push_back(Set::intersect(faces));
        }
        return Set::unite(cells);
    }

    Box box(double maxHalfWidth = 1.0, double centreRange = 1.0) {
        Box b;
        for (Dimension d : dims_) {
            double c = uniform(-centreRange, centreRange), h = uniform(0, maxHalfWidth);
            b.set(d, Interval(c - h, c + h));
        }
        return b;
    }

    Point pointIn(const Box& b) {
        Point p;
        for (Dimension d : dims_) {
            Interval i = b[d];
            int corner = integer(0, 5); // corners are where rounding errors bite
            p.set(d, corner == 0 ? i.lo() : corner == 1 ? i.hi() : uniform(i.lo(), i.hi()));
        }
        return p;
    }

    Point point(double range = 1.5) {
        Point p;
        for (Dimension d : dims_)
            p.set(d, uniform(-range, range));
        return p;
    }

  private:
    Dimension pick() { return dims_[static_cast<std::size_t>(integer(0, int(dims_.size()) - 1))]; }
    std::mt19937_64 rng_;
    std::vector<Dimension> dims_;
};

} // namespace orienteer::test
