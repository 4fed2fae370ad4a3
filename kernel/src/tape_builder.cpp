#include "tape_builder.hpp"

#include "ops.hpp"

#include <algorithm>
#include <memory>

namespace orienteer::kernel {

namespace {
// Operators through which only the sign of an operand reaches the result.
bool signTransparent(Op op) {
    return op == Op::Min || op == Op::Max || op == Op::Neg || op == Op::Abs;
}
} // namespace

void TapeBuilder::compact() {
    const std::size_t n = clauses.size();
    std::vector<std::uint8_t> live(n, 0);
    live[n - 1] = 1;
    for (std::size_t k = n; k-- > 0;) {
        if (!live[k]) continue;
        int ar = detail::arity(clauses[k].op);
        if (ar >= 1) live[clauses[k].a] = 1;
        if (ar >= 2) live[clauses[k].b] = 1;
    }
    if (std::find(live.begin(), live.end(), 0) == live.end()) return;
    std::vector<std::uint32_t> map(n, detail::kNone);
    std::vector<Tape::Clause> kept;
    for (std::size_t k = 0; k < n; ++k) {
        if (!live[k]) continue;
        Tape::Clause c = clauses[k];
        int ar = detail::arity(c.op);
        if (ar >= 1) c.a = map[c.a];
        if (ar >= 2) c.b = map[c.b];
        map[k] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(c);
    }
    clauses = std::move(kept);
}

Tape TapeBuilder::finish() {
    auto data = std::make_shared<Tape::Data>();
    if (clauses.empty()) constant(0.0);
    compact();
    const std::size_t n = clauses.size();
    // Last use of each clause; the root (last clause) lives to the end.
    std::vector<std::uint32_t> lastUse(n, 0);
    for (std::uint32_t k = 0; k < n; ++k) {
        int ar = detail::arity(clauses[k].op);
        if (ar >= 1) lastUse[clauses[k].a] = k;
        if (ar >= 2) lastUse[clauses[k].b] = k;
    }
    lastUse[n - 1] = detail::kNone;
    std::vector<std::uint32_t> slotOf(n), freeSlots;
    std::uint32_t slotCount = 0;
    for (std::uint32_t k = 0; k < n; ++k) {
        Tape::Clause& c = clauses[k];
        int ar = detail::arity(c.op);
        if (ar >= 1) c.sa = slotOf[c.a];
        if (ar >= 2) c.sb = slotOf[c.b];
        // Allocate before freeing the operands, so out never aliases sa / sb.
        if (!freeSlots.empty()) {
            slotOf[k] = freeSlots.back();
            freeSlots.pop_back();
        } else {
            slotOf[k] = slotCount++;
        }
        c.out = slotOf[k];
        if (ar >= 1 && lastUse[c.a] == k) freeSlots.push_back(slotOf[c.a]);
        if (ar >= 2 && lastUse[c.b] == k && c.b != c.a) freeSlots.push_back(slotOf[c.b]);
    }
    // Sign-only flags: the root, and clauses used only by sign-only min/max/neg/abs.
    std::vector<std::uint8_t> sign(n, 1);
    for (std::size_t k = n; k-- > 0;) {
        const Tape::Clause& c = clauses[k];
        bool passes = sign[k] && signTransparent(c.op);
        int ar = detail::arity(c.op);
        if (ar >= 1 && !passes) sign[c.a] = 0;
        if (ar >= 2 && !passes) sign[c.b] = 0;
    }
    data->clauses = std::move(clauses);
    data->terms = std::move(terms);
    data->inputs = std::move(inputs);
    data->signOnly = std::move(sign);
    data->slotCount = slotCount;
    return Tape(std::shared_ptr<const Tape::Data>(std::move(data)));
}

} // namespace orienteer::kernel
