#include "orienteer/kernel/model.hpp"

#include "orienteer/kernel/eval_interval.hpp"

#include <stdexcept>

namespace orienteer::kernel {
namespace {
IntervalEvaluator& evaluator() {
    thread_local IntervalEvaluator e; // one per thread: divide() may run on many threads
    return e;
}
} // namespace

Decision Decision::leaf() {
    static const Dimension placeholder = Dimension::named("(no division)");
    return {false, placeholder, 0.0};
}

Model::Model(Box box, std::span<const Set> sets, PruneMode mode)
    : box_(std::move(box)), mode_(mode) {
    IntervalEvaluator& e = evaluator();
    for (const Set& s : sets) {
        auto [range, tape] = e.evalAndPrune(Tape::compile(s), box_, mode_);
        tapes_.push_back(std::move(tape));
        ranges_.push_back(range);
    }
}

Model::Model(Box box, std::span<const Tape> tapes, PruneMode mode)
    : box_(std::move(box)), mode_(mode) {
    IntervalEvaluator& e = evaluator();
    for (const Tape& t : tapes) {
        auto [range, tape] = e.evalAndPrune(t, box_, mode_);
        tapes_.push_back(std::move(tape));
        ranges_.push_back(range);
    }
}

Membership Model::membership(std::size_t set) const {
    const Interval& r = ranges_.at(set);
    if (!r.isEmpty() && r.hi() < 0) return Membership::Solid;
    if (!r.isEmpty() && r.lo() > 0) return Membership::Air;
    return Membership::Surface;
}

bool Model::anyUndecided() const {
    for (std::size_t i = 0; i < ranges_.size(); ++i)
        if (membership(i) == Membership::Surface) return true;
    return false;
}

std::pair<Model, Model> Model::split(Dimension dim, double at) const {
    Interval v = box_[dim];
    if (v.isEmpty() || !(v.lo() < at && at < v.hi()))
        throw std::invalid_argument("Model::split: split value is not strictly inside the box in "
                                    "dimension '" +
                                    dim.name() + "'");
    auto [lb, ub] = box_.split(dim, at);
    double ratio = (at - v.lo()) / v.width();
    if (!(ratio > 0 && ratio < 1)) ratio = 0.5; // infinite widths
    IntervalEvaluator& e = evaluator();
    auto make = [&](Box b, double share) {
        Model m;
        m.box_ = std::move(b);
        m.mode_ = mode_;
        m.depth_ = depth_ + 1;
        m.fraction_ = fraction_ * share;
        m.tapes_.reserve(tapes_.size());
        for (const Tape& t : tapes_) {
            auto [range, tape] = e.evalAndPrune(t, m.box_, mode_);
            m.tapes_.push_back(std::move(tape));
            m.ranges_.push_back(range);
        }
        return m;
    };
    return {make(std::move(lb), ratio), make(std::move(ub), 1 - ratio)};
}

const Model& Model::lower() const {
    if (!children_) throw std::logic_error("Model::lower: the model has no children");
    return children_->first;
}
const Model& Model::upper() const {
    if (!children_) throw std::logic_error("Model::upper: the model has no children");
    return children_->second;
}
Model& Model::lower() {
    return const_cast<Model&>(std::as_const(*this).lower());
}
Model& Model::upper() {
    return const_cast<Model&>(std::as_const(*this).upper());
}

void Model::setChildren(Model lower, Model upper) {
    children_ = std::make_shared<std::pair<Model, Model>>(std::move(lower), std::move(upper));
}

std::size_t Model::leafCount() const {
    if (!children_) return 1;
    return children_->first.leafCount() + children_->second.leafCount();
}

DecisionPolicy halveLongest(unsigned maxDepth, double minWidth) {
    return [maxDepth, minWidth](const Model& m) {
        if (m.depth() >= maxDepth || !m.anyUndecided() || m.box().dimensions().empty())
            return Decision::leaf();
        Dimension d = m.box().longestDimension();
        Interval v = m.box()[d];
        if (!(v.width() > minWidth) || !(v.width() > 0)) return Decision::leaf();
        double at = v.mid();
        if (!(v.lo() < at && at < v.hi())) return Decision::leaf(); // too narrow to split
        return Decision::split(d, at);
    };
}

DivisionStatus divide(Model& model, const DecisionPolicy& decide, const DivisionOptions& options) {
    if (options.stop.stop_requested()) return DivisionStatus::Cancelled;
    Decision d = decide(model);
    if (!d.divide) {
        if (options.leaf) options.leaf(model);
        double done = options.done->fetch_add(model.volumeFraction()) + model.volumeFraction();
        if (options.progress) options.progress(done);
        return DivisionStatus::Completed;
    }
    auto [lo, hi] = model.split(d.dim, d.at);
    if (options.keepTree) {
        model.setChildren(std::move(lo), std::move(hi));
        if (divide(model.lower(), decide, options) == DivisionStatus::Cancelled)
            return DivisionStatus::Cancelled;
        return divide(model.upper(), decide, options);
    }
    if (divide(lo, decide, options) == DivisionStatus::Cancelled) return DivisionStatus::Cancelled;
    return divide(hi, decide, options);
}

} // namespace orienteer::kernel
