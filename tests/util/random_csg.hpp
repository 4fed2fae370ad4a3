#pragma once
// Seeded random sets for kernel property tests and benchmarks: CSG trees of flats (with an
// optional sprinkling of arithmetic and thin sets) over a given list of dimensions.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

#include <random>
#include <string>
#include <vector>

namespace orienteer::testing {

inline std::vector<kernel::Dimension> dimensions(const std::string& prefix, int count) {
    std::vector<kernel::Dimension> dims;
    for (int i = 0; i < count; ++i)
        dims.push_back(kernel::Dimension::named(prefix + std::to_string(i)));
    return dims;
}

struct RandomSetOptions {
    int flats = 12;               ///< leaves (approximately, for arithmetic)
    bool arithmetic = false;      ///< also +, ·, abs, squares above / between booleans
    double offsetRange = 0.6;     ///< offsets drawn from [-offsetRange, offsetRange]
    double termProbability = 0.7; ///< chance a dimension appears in a flat's normal
};

class RandomSets {
  public:
    explicit RandomSets(unsigned seed) : rng_(seed) {}

    std::mt19937& rng() { return rng_; }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }

    kernel::Set flat(const std::vector<kernel::Dimension>& dims, const RandomSetOptions& o) {
        std::vector<kernel::FlatTerm> terms;
        for (kernel::Dimension d : dims)
            if (uniform(0, 1) < o.termProbability) terms.push_back({d, uniform(-1, 1)});
        if (terms.empty()) terms.push_back({dims[integer(0, int(dims.size()) - 1)], 1.0});
        return kernel::Set::flat(terms, uniform(-o.offsetRange, o.offsetRange));
    }

    kernel::Set set(const std::vector<kernel::Dimension>& dims, const RandomSetOptions& o = {}) {
        return build(dims, o, o.flats);
    }

    kernel::Point point(const std::vector<kernel::Dimension>& dims, double lo = -1, double hi = 1) {
        kernel::Point p;
        for (kernel::Dimension d : dims)
            p.set(d, uniform(lo, hi));
        return p;
    }

  private:
    kernel::Set build(const std::vector<kernel::Dimension>& dims, const RandomSetOptions& o,
                      int leaves) {
        if (leaves <= 1) {
            kernel::Set f = flat(dims, o);
            if (o.arithmetic && uniform(0, 1) < 0.15) return abs(f) - kernel::Set::constant(0.05);
            return f;
        }
        const int left = integer(1, leaves - 1);
        kernel::Set a = build(dims, o, left), b = build(dims, o, leaves - left);
        const int choice = integer(0, o.arithmetic ? 6 : 3);
        switch (choice) {
        case 0:
            return a | b;
        case 1:
            return a & b;
        case 2:
            return difference(a, b);
        case 3:
            return !(a | b);
        case 4:
            return a + b; // value context below
        case 5:
            return a * b - kernel::Set::constant(0.01); // product of potentials
        default:
            return pow(a, 2) + b - kernel::Set::constant(0.02);
        }
    }

    std::mt19937 rng_;
};

} // namespace orienteer::testing
