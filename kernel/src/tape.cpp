#include "orienteer/kernel/tape.hpp"

#include "dag.hpp"
#include "tape_builder.hpp"

#include <algorithm>
#include <unordered_map>

namespace orienteer::kernel {

Tape::Tape() {
    static const Tape zero = TapeBuilder{}.finish(); // shared: default tapes cost nothing
    data_ = zero.data_;
}

Tape Tape::compile(const Set& s) {
    TapeBuilder builder;
    std::vector<const Node*> order = detail::topologicalOrder(s.node().get());
    std::unordered_map<const Node*, std::uint32_t> index;
    index.reserve(order.size());
    for (const Node* n : order) {
        Clause c{};
        c.op = n->op();
        switch (n->op()) {
        case Op::Constant:
            index[n] = builder.constant(n->value());
            continue;
        case Op::Var:
            c.a = builder.row(n->var());
            break;
        case Op::Flat:
            c.a = static_cast<std::uint32_t>(builder.terms.size());
            c.b = static_cast<std::uint32_t>(n->terms().size());
            c.imm = n->value();
            for (const FlatTerm& t : n->terms())
                builder.terms.push_back({builder.row(t.dim), t.coefficient});
            break;
        default:
            c.a = index.at(n->a().get());
            if (n->op() == Op::Pow)
                c.b = n->exponent();
            else if (detail::isBinary(n->op()))
                c.b = index.at(n->b().get());
        }
        index[n] = builder.push(c);
    }
    // The root must be the last clause (a constant root may have been deduplicated earlier).
    std::uint32_t root = index.at(order.back());
    if (root != builder.clauses.size() - 1) {
        Clause c = builder.clauses[root];
        builder.push(c);
    }
    return builder.finish();
}

std::size_t Tape::size() const {
    return data_->clauses.size();
}
std::size_t Tape::slotCount() const {
    return data_->slotCount;
}
std::span<const Tape::Clause> Tape::clauses() const {
    return data_->clauses;
}
std::span<const Tape::Term> Tape::terms() const {
    return data_->terms;
}
std::span<const Dimension> Tape::inputs() const {
    return data_->inputs;
}
std::uint32_t Tape::resultSlot() const {
    return data_->clauses.back().out;
}
bool Tape::signOnly(std::size_t clause) const {
    return data_->signOnly.at(clause) != 0;
}
bool Tape::isConstant() const {
    return data_->clauses.size() == 1 && data_->clauses[0].op == Op::Constant;
}

Set Tape::toSet() const {
    const Data& d = *data_;
    std::vector<Set> sets;
    sets.reserve(d.clauses.size());
    for (const Clause& c : d.clauses) {
        auto A = [&] { return sets[c.a]; };
        auto B = [&] { return sets[c.b]; };
        switch (c.op) {
        case Op::Constant:
            sets.push_back(Set::constant(c.imm));
            break;
        case Op::Var:
            sets.push_back(Set::var(d.inputs[c.a]));
            break;
        case Op::Flat: {
            // Already normalised: intern as is (re-normalising could change the last bit).
            std::vector<FlatTerm> terms;
            for (std::uint32_t i = 0; i < c.b; ++i)
                terms.push_back({d.inputs[d.terms[c.a + i].row], d.terms[c.a + i].coefficient});
            std::sort(terms.begin(), terms.end(),
                      [](const FlatTerm& x, const FlatTerm& y) { return x.dim < y.dim; });
            sets.emplace_back(
                detail::intern(Op::Flat, c.imm, 0, std::move(terms), nullptr, nullptr));
            break;
        }
        default: // every operator: children are built already (topological order)
            sets.push_back(detail::applyOp(c.op, A(), detail::isUnary(c.op) ? Set() : B(),
                                           c.op == Op::Pow ? c.b : 0));
            break;
        }
    }
    return sets.back();
}

} // namespace orienteer::kernel
