#include "rewrite.hpp"

#include "dag.hpp"

#include "orienteer/kernel/evaluate.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace orienteer::kernel::detail {
namespace {

bool isConst(const Set& s) {
    return s.isConstant();
}
double constValue(const Set& s) {
    return s.node()->value();
}
bool isConst(const Set& s, double v) {
    return s.isConstant() && constValue(s) == v;
}

/// A parent with this op passes "only the sign matters" on to its children.
bool preservesSignOnly(Op op) {
    switch (op) {
    case Op::Neg:
    case Op::Abs:
    case Op::Sqrt:
    case Op::Ssqrt:
    case Op::Pow:
    case Op::Mul:
    case Op::Div:
    case Op::Min:
    case Op::Max:
        return true;
    default:
        return false;
    }
}

/// Constant folding through the reference evaluator, so folded values agree with evaluation.
Set folded(const Set& s) {
    return Set::constant(evaluate(s, Point()));
}

Set flatValue(const std::map<Dimension, double>& coefficients, double offset, bool signOnly) {
    std::vector<FlatTerm> terms;
    double norm2 = 0.0;
    for (auto [d, c] : coefficients) {
        if (c == 0.0) continue;
        terms.push_back({d, c});
        norm2 += c * c;
    }
    if (terms.empty()) return Set::constant(offset);
    Set f = Set::flat(std::move(terms), offset);
    const double r = std::sqrt(norm2);
    if (signOnly || std::abs(r - 1.0) <= 4 * std::numeric_limits<double>::epsilon()) return f;
    return scaled(r, f);
}

class Substituter {
  public:
    Substituter(const Set& root, const DimensionMap& map) : context_(root), map_(map) {}

    Set run() {
        const auto& order = context_.order();
        memo_.reserve(order.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            memo_.push_back(rewrite(i));
        return memo_.back();
    }

  private:
    Set rewrite(std::size_t i) {
        const Set s(context_.order()[i]);
        const Node& n = *s.node();
        const bool signOnly = context_.signOnly(i);
        switch (n.op()) {
        case Op::Constant:
            return s;
        case Op::Var:
            return rewriteVar(s);
        case Op::Flat:
            return rewriteFlat(s, signOnly);
        default:
            break;
        }
        const Set& a = memo_[context_.child(i, 0)];
        const Set& b = isBinary(n.op()) ? memo_[context_.child(i, 1)] : a;
        if (a.node() == n.a() && (!isBinary(n.op()) || b.node() == n.b())) return s;
        return rebuild(n, a, b, signOnly);
    }

    Set rewriteVar(const Set& s) {
        auto it = map_.find(s.node()->var());
        if (it == map_.end()) return s;
        Set result = it->second.constant;
        for (const auto& [k, c] : it->second.coefficients)
            result = add(result, mul(c, Set::var(k)));
        return result;
    }

    Set rewriteFlat(const Set& s, bool signOnly) {
        const Node& n = *s.node();
        std::map<Dimension, double> numeric;
        double offset = n.value();
        struct Symbolic {
            double n;
            Set c;
        };
        std::map<Dimension, std::vector<Symbolic>> symbolic;
        std::vector<Symbolic> extra;
        bool touched = false;
        for (const FlatTerm& t : n.terms()) {
            auto it = map_.find(t.dim);
            if (it == map_.end()) {
                numeric[t.dim] += t.coefficient;
                continue;
            }
            touched = true;
            for (const auto& [k, c] : it->second.coefficients) {
                if (isConst(c))
                    numeric[k] += t.coefficient * constValue(c);
                else
                    symbolic[k].push_back({t.coefficient, c});
            }
            const Set& e = it->second.constant;
            if (isConst(e))
                offset += t.coefficient * constValue(e);
            else
                extra.push_back({t.coefficient, e});
        }
        if (!touched) return s;
        if (symbolic.empty() && extra.empty()) return flatValue(numeric, offset, signOnly);
        // A numeric coefficient of a dimension that also receives symbolic ones joins its sum.
        std::map<Dimension, double> joined;
        for (const auto& entry : symbolic) {
            if (auto it = numeric.find(entry.first); it != numeric.end()) {
                joined[entry.first] = it->second;
                numeric.erase(it);
            }
        }
        double norm2 = 0.0;
        for (auto [d, c] : numeric)
            norm2 += c * c;
        const double r = std::sqrt(norm2);
        // Sign-only: the whole expression is divided by r, so its constant part is a unit flat.
        const double scale = (signOnly && r > 0.0) ? 1.0 / r : 1.0;
        Set result = flatValue(numeric, offset, signOnly);
        for (const auto& [k, parts] : symbolic) {
            Set coefficient = Set::constant(joined.count(k) ? joined[k] * scale : 0.0);
            for (const Symbolic& part : parts)
                coefficient = add(coefficient, scaled(part.n * scale, part.c));
            result = add(result, mul(coefficient, Set::var(k)));
        }
        for (const Symbolic& part : extra)
            result = add(result, scaled(part.n * scale, part.c));
        return result;
    }

    SignContext context_;
    const DimensionMap& map_;
    std::vector<Set> memo_; // by position in context_.order()
};

void addTerm(std::vector<std::pair<Dimension, double>>& terms, Dimension d, double c) {
    for (auto& [dim, coefficient] : terms) {
        if (dim == d) {
            coefficient += c;
            return;
        }
    }
    terms.emplace_back(d, c);
}

LinearDecomposition scaledDecomposition(LinearDecomposition d, double factor) {
    for (auto& term : d.terms)
        term.second *= factor;
    d.constant *= factor;
    if (d.remainder) d.remainder = scaled(factor, *d.remainder);
    return d;
}

LinearDecomposition combined(LinearDecomposition x, const LinearDecomposition& y, double sign) {
    for (const auto& [d, c] : y.terms)
        addTerm(x.terms, d, sign * c);
    x.constant += sign * y.constant;
    if (y.remainder) {
        Set r = sign > 0 ? *y.remainder : neg(*y.remainder);
        x.remainder = x.remainder ? add(*x.remainder, r) : r;
    }
    return x;
}

bool isPureConstant(const LinearDecomposition& d) {
    return d.terms.empty() && !d.remainder;
}

} // namespace

SignContext::SignContext(const Set& root) {
    // Post-order (children first); its reverse visits every parent before its children.
    constexpr std::uint32_t kOpen = std::numeric_limits<std::uint32_t>::max();
    std::unordered_map<const Node*, std::uint32_t> position;
    std::vector<std::pair<NodePtr, bool>> stack{{root.node(), false}};
    while (!stack.empty()) {
        auto [n, expanded] = std::move(stack.back());
        stack.pop_back();
        if (expanded) {
            std::array<std::uint32_t, 2> children{0, 0};
            if (isUnary(n->op()) || isBinary(n->op())) children[0] = position.at(n->a().get());
            if (isBinary(n->op())) children[1] = position.at(n->b().get());
            position[n.get()] = static_cast<std::uint32_t>(order_.size());
            order_.push_back(std::move(n));
            children_.push_back(children);
            continue;
        }
        if (!position.try_emplace(n.get(), kOpen).second) continue;
        stack.emplace_back(n, true);
        if (isBinary(n->op())) stack.emplace_back(n->b(), false);
        if (isUnary(n->op()) || isBinary(n->op())) stack.emplace_back(n->a(), false);
    }
    signOnly_.assign(order_.size(), 1);
    for (std::size_t i = order_.size(); i-- > 0;) {
        const Op op = order_[i]->op();
        const bool passOn = signOnly_[i] && preservesSignOnly(op);
        if (!passOn && (isUnary(op) || isBinary(op))) signOnly_[children_[i][0]] = 0;
        if (!passOn && isBinary(op)) signOnly_[children_[i][1]] = 0;
    }
}

Set add(const Set& a, const Set& b) {
    if (isConst(a) && isConst(b)) return Set::constant(constValue(a) + constValue(b));
    if (isConst(a, 0.0)) return b;
    if (isConst(b, 0.0)) return a;
    if (b.op() == Op::Neg) return sub(a, Set(b.node()->a()));
    return a + b;
}

Set sub(const Set& a, const Set& b) {
    if (isConst(a) && isConst(b)) return Set::constant(constValue(a) - constValue(b));
    if (isConst(b, 0.0)) return a;
    if (isConst(a, 0.0)) return neg(b);
    if (b.op() == Op::Neg) return add(a, Set(b.node()->a()));
    return a - b;
}

Set neg(const Set& a) {
    if (isConst(a)) return Set::constant(-constValue(a));
    if (a.op() == Op::Neg) return Set(a.node()->a());
    return -a;
}

Set mul(const Set& a, const Set& b) {
    if (isConst(a) && isConst(b)) return Set::constant(constValue(a) * constValue(b));
    if (isConst(a, 0.0) || isConst(b, 0.0)) return Set::constant(0.0);
    if (isConst(a, 1.0)) return b;
    if (isConst(b, 1.0)) return a;
    if (isConst(a, -1.0)) return neg(b);
    if (isConst(b, -1.0)) return neg(a);
    if (isConst(a) && b.op() == Op::Neg)
        return mul(Set::constant(-constValue(a)), Set(b.node()->a()));
    if (isConst(b) && a.op() == Op::Neg)
        return mul(Set::constant(-constValue(b)), Set(a.node()->a()));
    return a * b;
}

Set scaled(double factor, const Set& a) {
    return mul(Set::constant(factor), a);
}

Set rebuild(const Node& original, const Set& a, const Set& b, bool signOnly) {
    const Op op = original.op();
    switch (op) {
    case Op::Add:
        return add(a, b);
    case Op::Sub:
        return sub(a, b);
    case Op::Neg:
        return neg(a);
    case Op::Mul:
        if (signOnly) {
            for (auto [c, x] : {std::pair{a, b}, std::pair{b, a}}) {
                if (!isConst(c) || isConst(x)) continue;
                if (constValue(c) > 0) return x;
                if (constValue(c) < 0) return neg(x);
            }
        }
        return mul(a, b);
    case Op::Div:
        if (isConst(a) && isConst(b)) return folded(a / b);
        if (isConst(b, 1.0)) return a;
        if (signOnly && isConst(b) && constValue(b) > 0) return a;
        return a / b;
    case Op::Min:
    case Op::Max: {
        if (a == b) return a;
        if (isConst(a) && isConst(b)) return folded(detail::applyOp(op, a, b, 0));
        if (signOnly) {
            // Union (min): a SOLID constant wins everywhere, an AIR constant never decides.
            // Intersection (max): the other way round. A zero constant is kept.
            const double absorbing = op == Op::Min ? -1.0 : 1.0;
            for (auto [c, x] : {std::pair{a, b}, std::pair{b, a}}) {
                if (!isConst(c) || constValue(c) == 0.0) continue;
                return constValue(c) * absorbing > 0 ? c : x;
            }
        }
        return detail::applyOp(op, a, b, 0);
    }
    default:
        break;
    }
    if (isUnary(op)) {
        Set s = detail::applyOp(op, a, Set(), original.exponent());
        return isConst(a) ? folded(s) : s;
    }
    throw std::logic_error("rewrite: rebuild called for a leaf");
}

Set substituteAffine(const Set& root, const DimensionMap& map) {
    if (map.empty()) return root;
    Substituter substituter(root, map);
    return substituter.run();
}

LinearDecomposition decompose(const Set& e) {
    const Node& n = *e.node();
    LinearDecomposition d;
    switch (n.op()) {
    case Op::Constant:
        d.constant = n.value();
        return d;
    case Op::Var:
        d.terms.emplace_back(n.var(), 1.0);
        return d;
    case Op::Flat:
        for (const FlatTerm& t : n.terms())
            d.terms.emplace_back(t.dim, t.coefficient);
        d.constant = n.value();
        return d;
    case Op::Neg:
        return scaledDecomposition(decompose(Set(n.a())), -1.0);
    case Op::Add:
        return combined(decompose(Set(n.a())), decompose(Set(n.b())), 1.0);
    case Op::Sub:
        return combined(decompose(Set(n.a())), decompose(Set(n.b())), -1.0);
    case Op::Mul: {
        LinearDecomposition a = decompose(Set(n.a()));
        LinearDecomposition b = decompose(Set(n.b()));
        if (isPureConstant(a)) return scaledDecomposition(std::move(b), a.constant);
        if (isPureConstant(b)) return scaledDecomposition(std::move(a), b.constant);
        break;
    }
    case Op::Div: {
        LinearDecomposition b = decompose(Set(n.b()));
        if (isPureConstant(b) && b.constant != 0.0)
            return scaledDecomposition(decompose(Set(n.a())), 1.0 / b.constant);
        break;
    }
    default:
        break;
    }
    d.remainder = e;
    return d;
}

AffineImage imageOf(const Set& expression) {
    LinearDecomposition d = decompose(expression);
    AffineImage image;
    for (const auto& [dim, c] : d.terms)
        if (c != 0.0) image.coefficients.emplace_back(dim, Set::constant(c));
    image.constant = Set::constant(d.constant);
    if (d.remainder) image.constant = add(image.constant, *d.remainder);
    return image;
}

} // namespace orienteer::kernel::detail
