#pragma once
// The trigonometric algebra of the contact constraints (thesis §6.2–6.6, contact_constraint.hpp):
// polynomials in cos and sin of the rotation angles, affine in the translation dimensions, and
// the pose of a moving piece relative to a fixed one written in them. Private to precise/.
//
// A pose's rotations are R_axis(φ_f) for angles φ_f affine in the C-space dimensions (a DOF, a
// cumulative joint angle θ1+θ2, a relative angle θa−θb: pose_chain.hpp). Each distinct angle is a
// factor; a monomial is Π_f cos^a_f(φ_f) sin^b_f(φ_f), b_f ∈ {0, 1} (sin² is rewritten 1 − cos²),
// packed 4 bits a factor: bits 0–2 a_f, bit 3 b_f (at most 16 factors, exponents ≤ 7). Within one
// factor these monomials are linearly independent; distinct factors may be dependent as functions
// (φ and φ+ψ), which only costs a missed simplification, never a wrong value.
#include "orienteer/mapmakers/precise/contact_constraint.hpp"

#include "orienteer/kernel/set.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::trig {

using kernel::Dimension;
using kernel::Set;

using Mono = std::uint64_t;
using Poly = std::map<Mono, double>;
using PolyVec = std::array<Poly, 3>;
using PolyMat = std::array<std::array<Poly, 3>, 3>;

constexpr int kMaxFactors = 16;
constexpr double kDrop = 1e-15; // coefficients below this are rounding residue of 0

unsigned cosExp(Mono m, int f);
unsigned sinExp(Mono m, int f);
Mono withFactor(Mono m, int f, unsigned c, unsigned s);
/// (monomial, coefficient) products of two monomials, sin² = 1 − cos² applied per factor.
void multiplyMonos(Mono a, Mono b, double coefficient, Poly& into);
Poly mul(const Poly& a, const Poly& b);
PolyVec rotate(const PolyMat& r, const Eigen::Vector3d& v);
Poly dot(const Eigen::Vector3d& c, const PolyVec& v);
PolyVec cross(const PolyVec& a, const Eigen::Vector3d& b);
bool isConstant(const Poly& p);
double constantPart(const Poly& p);
PolyMat identityMat();
PolyMat mulMat(const PolyMat& a, const PolyMat& b);

// --- Expressions: Σ_monomial monomial × (affine function of the translation dimensions) -------
struct Affine {
    std::vector<double> coef; ///< per translation dimension of the algebra
    double c = 0;
    bool linear() const {
        return std::any_of(coef.begin(), coef.end(), [](double v) { return v != 0; });
    }
};

class Algebra;

class Expr {
  public:
    explicit Expr(std::size_t dims) : dims_(dims) {}

    Affine& at(Mono m) {
        auto it = terms_.find(m);
        if (it == terms_.end())
            it = terms_.emplace(m, Affine{std::vector<double>(dims_, 0.0), 0}).first;
        return it->second;
    }
    void addConstant(const Poly& p, double s = 1.0) {
        for (auto [m, v] : p)
            at(m).c += v * s;
    }
    void add(const Expr& o, double s = 1.0) {
        for (const auto& [m, a] : o.terms_) {
            Affine& t = at(m);
            for (std::size_t i = 0; i < dims_; ++i)
                t.coef[i] += s * a.coef[i];
            t.c += s * a.c;
        }
    }
    /// += s × p × o
    void addProduct(const Poly& p, const Expr& o, double s) {
        for (auto [mp, cp] : p)
            for (const auto& [mo, a] : o.terms_) {
                Poly prod;
                multiplyMonos(mp, mo, cp * s, prod);
                for (auto [m, k] : prod) {
                    Affine& t = at(m);
                    for (std::size_t i = 0; i < dims_; ++i)
                        t.coef[i] += k * a.coef[i];
                    t.c += k * a.c;
                }
            }
    }
    void scale(double s) {
        for (auto& [m, a] : terms_) {
            for (double& v : a.coef)
                v *= s;
            a.c *= s;
        }
    }
    void clean() {
        for (auto it = terms_.begin(); it != terms_.end();) {
            Affine& a = it->second;
            for (double& v : a.coef)
                if (std::abs(v) < kDrop) v = 0;
            if (std::abs(a.c) < kDrop) a.c = 0;
            it = (!a.linear() && a.c == 0) ? terms_.erase(it) : std::next(it);
        }
    }
    double constant() const {
        auto it = terms_.find(0);
        return it == terms_.end() ? 0.0 : it->second.c;
    }
    void setConstant(double v) { at(0).c = v; }

    /// Same non-constant part (everything but monomial 0's constant), to relative 1e-12.
    bool sameShape(const Expr& o) const {
        auto significant = [](const Affine& a, bool isZero) {
            return a.linear() || (!isZero && a.c != 0);
        };
        auto itA = terms_.begin(), itB = o.terms_.begin();
        auto skip = [&](auto& it, const auto& end) {
            while (it != end && !significant(it->second, it->first == 0))
                ++it;
        };
        for (;;) {
            skip(itA, terms_.end());
            skip(itB, o.terms_.end());
            if (itA == terms_.end() || itB == o.terms_.end())
                return itA == terms_.end() && itB == o.terms_.end();
            if (itA->first != itB->first) return false;
            const Affine &a = itA->second, &b = itB->second;
            auto close = [](double x, double y) {
                return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)});
            };
            for (std::size_t i = 0; i < dims_; ++i)
                if (!close(a.coef[i], b.coef[i])) return false;
            if (itA->first != 0 && !close(a.c, b.c)) return false;
            ++itA, ++itB;
        }
    }

    Set emit(const Algebra& algebra) const;

  private:
    std::size_t dims_;
    std::map<Mono, Affine> terms_;
};

// The pose of a moving piece relative to a fixed one, as trigonometric polynomials:
// p ↦ R p + T with R a PolyMat and T an Expr vector (pose_chain.hpp). Angles of the factors are
// normalised to a positive leading coefficient (R_axis(−φ) is built from cos φ and −sin φ), so a
// nomad's θ and the inverse pose's −θ share the factor θ.
class Algebra {
  public:
    explicit Algebra(const RelativeMotion& motion) : dims_(motion.dims) {
        if (dims_ != 2 && dims_ != 3)
            throw std::invalid_argument("contact constraint: dims must be 2 or 3");
        for (const ChainElement& e : motion.chain.elements())
            if (e.kind == ChainElement::Kind::Translate)
                for (const LinearExpr& s : e.shift)
                    for (auto [d, c] : s.coef)
                        if (std::find(transDims_.begin(), transDims_.end(), d) == transDims_.end())
                            transDims_.push_back(d);
        // Design parameters enter like translations: affinely, beside them (§9.7).
        for (Dimension d : motion.parameters) {
            paramDims_.push_back(transDims_.size());
            transDims_.push_back(d);
        }
        parameterBase_ = motion.parameterBase;
        parameterReach_ = motion.parameterReach;
        parameterReach_.resize(paramDims_.size(), 0.0);
        // Rotations merge with their like neighbours in the rotation-only sequence (two
        // z-rotations separated by a translation are one cumulative angle for R, §8.3).
        std::vector<std::pair<Eigen::Vector3d, LinearExpr>> sequence;
        t_ = {Expr(transDims_.size()), Expr(transDims_.size()), Expr(transDims_.size())};
        for (const ChainElement& e : motion.chain.elements()) {
            if (e.kind == ChainElement::Kind::Rotate) {
                if (!sequence.empty() && sequence.back().first == e.axis) {
                    sequence.back().second = sequence.back().second + e.angle;
                    if (sequence.back().second.isZero()) sequence.pop_back();
                } else {
                    sequence.emplace_back(e.axis, e.angle);
                }
                continue;
            }
            const PolyMat prefix = matrixOf(sequence);
            for (int i = 0; i < 3; ++i) {
                Expr shift(transDims_.size());
                shift.at(0).c = e.shift[i].constant;
                for (auto [d, c] : e.shift[i].coef)
                    shift.at(0).coef[dimIndex(d)] = c;
                for (int r = 0; r < 3; ++r)
                    t_[r].addProduct(prefix[r][i], shift, 1.0);
            }
        }
        for (auto& x : t_)
            x.clean();
        r_ = matrixOf(sequence);
        maxTranslation_ = motion.chain.maxTranslation();
    }

    int dims() const { return dims_; }
    std::size_t transDims() const { return transDims_.size(); }
    Dimension transDim(std::size_t i) const { return transDims_[i]; }
    const PolyMat& r() const { return r_; }
    const Expr& t(int i) const { return t_[i]; }
    double maxTranslation() const { return maxTranslation_; }
    std::size_t parameterCount() const { return paramDims_.size(); }
    /// p_k − p0_k as an expression (affine, monomial 1).
    Expr parameterShift(std::size_t k) const {
        Expr e(transDims_.size());
        e.at(0).coef[paramDims_[k]] = 1;
        e.at(0).c = -parameterBase_[k];
        return e;
    }
    /// The largest |p_k − p0_k| over parameter k's range.
    double parameterReach(std::size_t k) const { return parameterReach_[k]; }
    std::size_t factorCount() const { return factors_.size(); }
    const LinearExpr& factor(std::size_t f) const { return factors_[f]; }
    /// Memo of emitted monomials: every term of a pair shares a few of them, and building one
    /// again costs a hash-consing lookup per node.
    std::map<Mono, Set>& monomials() const { return monomials_; }

  private:
    std::size_t dimIndex(Dimension d) const {
        return static_cast<std::size_t>(std::find(transDims_.begin(), transDims_.end(), d) -
                                        transDims_.begin());
    }

    // Factor index of an angle and the sign that normalises it.
    std::pair<int, double> internFactor(const LinearExpr& angle) {
        double lead = angle.coef.empty() ? angle.constant : angle.coef.begin()->second;
        const double sign = lead < 0 ? -1.0 : 1.0;
        const LinearExpr key = angle.scaled(sign);
        for (std::size_t f = 0; f < factors_.size(); ++f)
            if (factors_[f] == key) return {static_cast<int>(f), sign};
        if (factors_.size() >= kMaxFactors)
            throw std::length_error("contact constraint: more than 16 distinct rotation angles");
        factors_.push_back(key);
        return {static_cast<int>(factors_.size() - 1), sign};
    }

    PolyMat matrixOf(const std::vector<std::pair<Eigen::Vector3d, LinearExpr>>& sequence) {
        PolyMat r = identityMat();
        for (const auto& [axis, angle] : sequence) {
            PolyMat m;
            auto put = [&](int i, int j, Mono mono, double v) { m[i][j][mono] = v; };
            if (angle.isConstant()) {
                // A fixed origin's turn: a constant matrix, no factor.
                const Eigen::Matrix3d k =
                    Eigen::AngleAxisd(angle.constant, axis).toRotationMatrix();
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        if (k(i, j) != 0) put(i, j, 0, k(i, j));
                r = mulMat(r, m);
                continue;
            }
            const auto [f, sign] = internFactor(angle);
            const Mono c = withFactor(0, f, 1, 0), s = withFactor(0, f, 0, 1);
            std::optional<Axis> coordinate;
            for (Axis a : {Axis::X, Axis::Y, Axis::Z})
                if (axis == axisVector(a)) coordinate = a;
            if (!coordinate) {
                // Rodrigues: R(φ) = (I + K²) − cos φ K² + sin φ K for the unit axis, K its
                // cross-product matrix; the normalised angle is sign × factor, and only the sin
                // term is odd in it.
                Eigen::Matrix3d k;
                k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
                const Eigen::Matrix3d k2 = k * k;
                const Eigen::Matrix3d fixed = Eigen::Matrix3d::Identity() + k2;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        if (fixed(i, j) != 0) put(i, j, 0, fixed(i, j));
                        if (k2(i, j) != 0) put(i, j, c, -k2(i, j));
                        if (k(i, j) != 0) put(i, j, s, sign * k(i, j));
                    }
                r = mulMat(r, m);
                continue;
            }
            switch (*coordinate) {
            case Axis::X:
                put(0, 0, 0, 1);
                put(1, 1, c, 1), put(1, 2, s, -sign);
                put(2, 1, s, sign), put(2, 2, c, 1);
                break;
            case Axis::Y:
                put(1, 1, 0, 1);
                put(0, 0, c, 1), put(0, 2, s, sign);
                put(2, 0, s, -sign), put(2, 2, c, 1);
                break;
            case Axis::Z:
                put(2, 2, 0, 1);
                put(0, 0, c, 1), put(0, 1, s, -sign);
                put(1, 0, s, sign), put(1, 1, c, 1);
                break;
            }
            r = mulMat(r, m);
        }
        return r;
    }

    int dims_;
    std::vector<Dimension> transDims_;
    std::vector<std::size_t> paramDims_; // indices into transDims_ of the design parameters
    std::vector<double> parameterBase_, parameterReach_;
    std::vector<LinearExpr> factors_;
    PolyMat r_;
    std::array<Expr, 3> t_ = {Expr(0), Expr(0), Expr(0)};
    double maxTranslation_ = 0;
    mutable std::map<Mono, Set> monomials_;
};

/// The product of cosines and sines that monomial m stands for (memoised in the algebra).
Set monomialSet(const Algebra& algebra, Mono m);
/// An affine function as a kernel expression: a flat (unit normal, so its value is a signed
/// distance) times the normal's length, or a constant.
Set affineSet(const Algebra& algebra, const Affine& a);
/// Union (min) of terms; terms with the same non-constant part keep only the smallest constant
/// (in the translation-only cases this folds each union of parallel flats of §6.2 to the one
/// "most solid" flat, the identification the thesis mentions and leaves to pruning).
std::vector<Expr> reduceMin(std::vector<Expr> terms);
/// exactUnion of the emitted terms.
Set uniteExprs(const std::vector<Expr>& terms, const Algebra& algebra);

/// The motion with the roles of the pieces swapped (the fixed piece posed in the moving one's
/// frame).
RelativeMotion inverted(const RelativeMotion& m);

} // namespace orienteer::mapmakers::trig
