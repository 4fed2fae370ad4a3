#include "orienteer/mapmakers/scene/pose_chain.hpp"

#include "orienteer/mapmakers/scene/shape.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace orienteer::mapmakers {

using kernel::Dimension;
using kernel::Set;

LinearExpr LinearExpr::of(Dimension d, double scale) {
    LinearExpr e;
    if (scale != 0) e.coef[d] = scale;
    return e;
}

LinearExpr LinearExpr::value(double c) {
    LinearExpr e;
    e.constant = c;
    return e;
}

LinearExpr LinearExpr::operator+(const LinearExpr& o) const {
    LinearExpr r = *this;
    for (auto [d, c] : o.coef) {
        const double v = (r.coef[d] += c);
        if (v == 0) r.coef.erase(d);
    }
    r.constant += o.constant;
    return r;
}

LinearExpr LinearExpr::operator-() const {
    return scaled(-1.0);
}

LinearExpr LinearExpr::scaled(double s) const {
    if (s == 0) return {};
    LinearExpr r = *this;
    for (auto& [d, c] : r.coef)
        c *= s;
    r.constant *= s;
    return r;
}

Set LinearExpr::toSet() const {
    std::vector<Set> parts;
    for (auto [d, c] : coef) {
        const Set v = Set::var(d);
        parts.push_back(c == 1.0 ? v : c == -1.0 ? -v : Set::constant(c) * v);
    }
    if (constant != 0 || parts.empty()) parts.push_back(Set::constant(constant));
    Set s = parts.front();
    for (std::size_t i = 1; i < parts.size(); ++i)
        s = s + parts[i];
    return s;
}

std::pair<double, double> bounds(const LinearExpr& e,
                                 const std::map<Dimension, std::pair<double, double>>& r) {
    double lo = e.constant, hi = e.constant;
    for (auto [d, c] : e.coef) {
        const auto it = r.find(d);
        if (it == r.end()) {
            lo = -INFINITY, hi = INFINITY; // unknown range: unbounded
            continue;
        }
        const double a = c * it->second.first, b = c * it->second.second;
        lo += std::min(a, b);
        hi += std::max(a, b);
    }
    return {lo, hi};
}

namespace {
bool isIdentityElement(const ChainElement& e) {
    if (e.kind == ChainElement::Kind::Rotate) return e.angle.isZero();
    return std::all_of(e.shift.begin(), e.shift.end(),
                       [](const LinearExpr& s) { return s.isZero(); });
}
} // namespace

void PoseChain::push(ChainElement e) {
    if (isIdentityElement(e)) return;
    if (!elements_.empty()) {
        ChainElement& last = elements_.back();
        if (last.kind == e.kind && e.kind == ChainElement::Kind::Rotate && last.axis == e.axis) {
            last.angle = last.angle + e.angle;
            if (isIdentityElement(last)) elements_.pop_back();
            return;
        }
        if (last.kind == e.kind && e.kind == ChainElement::Kind::Translate) {
            for (int i = 0; i < 3; ++i)
                last.shift[i] = last.shift[i] + e.shift[i];
            if (isIdentityElement(last)) elements_.pop_back();
            return;
        }
    }
    elements_.push_back(std::move(e));
}

void PoseChain::rotate(Axis axis, const LinearExpr& angle) {
    rotate(axisVector(axis), angle);
}

void PoseChain::rotate(const Eigen::Vector3d& unitAxis, const LinearExpr& angle) {
    ChainElement e;
    e.kind = ChainElement::Kind::Rotate;
    e.axis = unitAxis;
    e.angle = angle;
    push(std::move(e));
}

std::optional<Axis> ChainElement::coordinateAxis() const {
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        if (axis == axisVector(a)) return a;
    return std::nullopt;
}

void PoseChain::translate(const std::array<LinearExpr, 3>& shift) {
    ChainElement e;
    e.kind = ChainElement::Kind::Translate;
    e.shift = shift;
    push(std::move(e));
}

void PoseChain::translate(const Eigen::Vector3d& shift) {
    translate(
        {LinearExpr::value(shift.x()), LinearExpr::value(shift.y()), LinearExpr::value(shift.z())});
}

PoseChain PoseChain::nomad(const std::vector<Dof>& dofs) {
    PoseChain c;
    std::array<LinearExpr, 3> t;
    for (const Dof& d : dofs) {
        const Dimension dim = Dimension::named(d.fullName);
        c.setRange(dim, d.lo, d.hi);
        if (d.type == DofType::Translate) {
            auto& slot = t[static_cast<int>(d.axis)];
            slot = slot + LinearExpr::of(dim);
        }
    }
    c.translate(t);
    // A rotation about a pivot c is Trans(c) R Trans(−c) (docs/scene-format.md "Pivots");
    // the constant shifts merge with their neighbours.
    for (const Dof& d : dofs) {
        if (d.type != DofType::Rotate) continue;
        if (!d.pivot.isZero()) c.translate(Eigen::Vector3d(d.pivot));
        c.rotate(d.axis, LinearExpr::of(Dimension::named(d.fullName)));
        if (!d.pivot.isZero()) c.translate(Eigen::Vector3d(-d.pivot));
    }
    return c;
}

PoseChain PoseChain::link(const Manipulator& arm, const std::vector<Dof>& armDofs,
                          std::size_t link) {
    PoseChain c;
    c.translate(arm.base);
    std::size_t dof = 0;
    for (std::size_t i = 0; i <= link; ++i) {
        const Link& l = arm.links[i];
        if (i > 0) c.translate(arm.links[i - 1].next);
        c.translate(l.originTranslate); // O_i: constant translation, then constant rotations
        for (const auto& step : l.originRotate)
            c.rotate(step.axis, LinearExpr::value(step.angle));
        const Joint& j = l.joint;
        if (j.type == JointType::Fixed) continue;
        const Dof& d = armDofs.at(dof++);
        const Dimension dim = Dimension::named(d.fullName);
        c.setRange(dim, d.lo, d.hi);
        if (j.type == JointType::Revolute) {
            c.rotate(j.axis, LinearExpr::of(dim));
        } else {
            std::array<LinearExpr, 3> t;
            for (int k = 0; k < 3; ++k)
                t[k] = LinearExpr::of(dim, j.axis[k]);
            c.translate(t);
        }
    }
    return c;
}

PoseChain PoseChain::inverse() const {
    return relative(*this, PoseChain()); // this⁻¹ · identity
}

PoseChain PoseChain::relative(const PoseChain& b, const PoseChain& a) {
    std::size_t common = 0;
    while (common < a.elements_.size() && common < b.elements_.size() &&
           a.elements_[common] == b.elements_[common])
        ++common;
    PoseChain r;
    r.ranges_ = a.ranges_;
    r.ranges_.insert(b.ranges_.begin(), b.ranges_.end());
    for (std::size_t i = b.elements_.size(); i-- > common;) {
        const ChainElement& e = b.elements_[i];
        if (e.kind == ChainElement::Kind::Rotate)
            r.rotate(e.axis, -e.angle);
        else
            r.translate({-e.shift[0], -e.shift[1], -e.shift[2]});
    }
    for (std::size_t i = common; i < a.elements_.size(); ++i)
        r.push(a.elements_[i]);
    return r;
}

// Largest length of a translation element's shift over the ranges (a bound that holds in any
// rotated frame).
double PoseChain::shiftBound(const ChainElement& e) const {
    double n2 = 0;
    for (const LinearExpr& x : e.shift) {
        const auto [lo, hi] = mapmakers::bounds(x, ranges_);
        const double m = std::max(std::abs(lo), std::abs(hi));
        n2 += m * m;
    }
    return std::sqrt(n2);
}

double PoseChain::maxTranslation() const {
    double s = 0;
    for (const ChainElement& e : elements_)
        if (e.kind == ChainElement::Kind::Translate) s += shiftBound(e);
    return s;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> PoseChain::translationBounds() const {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    bool rotated = false;
    for (const ChainElement& e : elements_) {
        if (e.kind == ChainElement::Kind::Rotate) {
            rotated = true;
            continue;
        }
        if (!rotated) {
            for (int i = 0; i < 3; ++i) {
                const auto [l, h] = mapmakers::bounds(e.shift[i], ranges_);
                lo[i] += l;
                hi[i] += h;
            }
            continue;
        }
        const double r = shiftBound(e);
        lo -= Eigen::Vector3d::Constant(r);
        hi += Eigen::Vector3d::Constant(r);
    }
    return {lo, hi};
}

std::pair<Eigen::Matrix3d, Eigen::Vector3d>
PoseChain::evaluate(const std::map<Dimension, double>& values) const {
    auto at = [&](const LinearExpr& x) {
        double v = x.constant;
        for (auto [d, c] : x.coef)
            v += c * values.at(d);
        return v;
    };
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (const ChainElement& e : elements_) {
        if (e.kind == ChainElement::Kind::Rotate) {
            r = r * Eigen::AngleAxisd(at(e.angle), e.axis).toRotationMatrix();
        } else {
            t += r * Eigen::Vector3d(at(e.shift[0]), at(e.shift[1]), at(e.shift[2]));
        }
    }
    return {r, t};
}

} // namespace orienteer::mapmakers
