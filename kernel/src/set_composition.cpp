#include "orienteer/kernel/set_composition.hpp"

#include "dag.hpp"

#include <algorithm>
#include <unordered_map>

namespace orienteer::kernel {

namespace {

struct Counts {
    double flats = 0, primitives = 0, maxPrimitiveFlats = 0;
    bool boolean = false; ///< a union/intersection, or a complement (Neg) of one
};

} // namespace

SetComposition composition(const Set& s) {
    std::unordered_map<const Node*, Counts> counts;
    // Children come before their parents in topological order.
    for (const Node* x : detail::topologicalOrder(s.node().get())) {
        Counts c;
        const Counts* a = x->a() ? &counts.at(x->a().get()) : nullptr;
        const Counts* b = x->b() ? &counts.at(x->b().get()) : nullptr;
        c.flats =
            (x->op() == Op::Flat || x->op() == Op::Var) + (a ? a->flats : 0) + (b ? b->flats : 0);
        c.boolean = x->op() == Op::Min || x->op() == Op::Max || (x->op() == Op::Neg && a->boolean);
        if (c.boolean) {
            // A primitive ends below a boolean: each non-boolean child is one.
            for (const Counts* k : {a, b}) {
                if (!k) continue;
                c.primitives += k->boolean ? k->primitives : 1;
                c.maxPrimitiveFlats =
                    std::max(c.maxPrimitiveFlats, k->boolean ? k->maxPrimitiveFlats : k->flats);
            }
        }
        counts.emplace(x, c);
    }
    const Counts& root = counts.at(s.node().get());
    if (!root.boolean) return {root.flats, root.flats > 0 ? 1.0 : 0.0, root.flats};
    return {root.flats, root.primitives, root.maxPrimitiveFlats};
}

} // namespace orienteer::kernel
