#include "prunable_form.hpp"

#include <unordered_map>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::detail {

using kernel::NodePtr;
using kernel::Op;
using kernel::Set;

namespace {

// X when n is 0.5 · (X + |X|) (isMax) or 0.5 · (X − |X|), else null.
const NodePtr* halfPattern(const NodePtr& n, bool& isMax) {
    if (n->op() != Op::Mul) return nullptr;
    auto isHalf = [](const NodePtr& c) { return c->op() == Op::Constant && c->value() == 0.5; };
    const NodePtr* e = isHalf(n->a()) ? &n->b() : isHalf(n->b()) ? &n->a() : nullptr;
    if (!e) return nullptr;
    const NodePtr& s = *e;
    if (s->op() == Op::Add) {
        isMax = true;
        if (s->a()->op() == Op::Abs && s->a()->a() == s->b()) return &s->b();
        if (s->b()->op() == Op::Abs && s->b()->a() == s->a()) return &s->a();
    }
    if (s->op() == Op::Sub && s->b()->op() == Op::Abs && s->b()->a() == s->a()) {
        isMax = false;
        return &s->a();
    }
    return nullptr;
}

} // namespace

kernel::Set prunableForm(const kernel::Set& s) {
    // Post-order over the DAG without recursion (sets can be deep); nodes above no pattern are
    // kept as they are, so the rewrite only re-interns the ancestors of rewritten nodes. The
    // factories' simplifications cannot fire on a rebuilt parent: they test for constant, flat,
    // Neg or Abs operands, and a rewritten operand is a Min/Max node where the original was a Mul.
    std::unordered_map<const kernel::Node*, Set> done;
    std::vector<std::pair<NodePtr, bool>> stack{{s.node(), false}};
    while (!stack.empty()) {
        auto [n, expanded] = stack.back();
        stack.pop_back();
        if (done.count(n.get())) continue;
        bool isMax = false;
        const NodePtr* x = halfPattern(n, isMax);
        if (!expanded) {
            stack.emplace_back(n, true);
            if (x)
                stack.emplace_back(*x, false);
            else if (n->a()) {
                stack.emplace_back(n->a(), false);
                if (n->b()) stack.emplace_back(n->b(), false);
            }
            continue;
        }
        Set r(n);
        if (x) {
            const Set& xs = done.at(x->get());
            r = isMax ? (xs & Set::constant(0.0)) : (xs | Set::constant(0.0));
        } else if (n->a()) {
            const Set& a = done.at(n->a().get());
            const Set b = n->b() ? done.at(n->b().get()) : Set();
            if (a.node() != n->a() || (n->b() && b.node() != n->b()))
                r = kernel::applyOp(n->op(), a, b, n->exponent());
        }
        done.emplace(n.get(), r);
    }
    return done.at(s.node().get());
}

} // namespace orienteer::mapmakers::detail
