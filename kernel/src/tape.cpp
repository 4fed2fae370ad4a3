#include "orienteer/kernel/tape.hpp"

#include "dag.hpp"
#include "tape_builder.hpp"

#include <algorithm>
#include <cstdint>

namespace orienteer::kernel {

Tape::Tape() {
    static const Tape zero = TapeBuilder{}.finish(); // shared: default tapes cost nothing
    data_ = zero.data_;
}

namespace {

// Node → clause index while compiling: open addressing over {node, clause} pairs, sized once for
// every node alive in the process (the set's distinct nodes are among them, so it never grows)
// at load ≤ 0.7. (A std::unordered_map here, beside topologicalOrder's own visited set, was a
// third of a big map's compile-time peak: one 32-byte list node per DAG node, and a table grown
// by doubling holds 2 to 4 slots per node and, while it grows, both arrays.)
__extension__ typedef unsigned __int128 U128;

class NodeIndex {
  public:
    static constexpr std::uint32_t kUnset = 0xffffffffu;
    explicit NodeIndex(std::size_t capacity)
        : slots_(std::max<std::size_t>(64, capacity * 10 / 7 + 2)) {}
    /// Adds n (clause kUnset); false when it is there already.
    bool insert(const Node* n) {
        if (10 * (count_ + 1) > 7 * slots_.size()) grow(); // only if liveNodeCount() was short
        Entry& e = probe(n);
        if (e.node) return false;
        e.node = n;
        ++count_;
        return true;
    }
    /// The clause of n, which must have been inserted.
    std::uint32_t& operator[](const Node* n) { return probe(n).clause; }

  private:
    struct Entry {
        const Node* node = nullptr;
        std::uint32_t clause = kUnset;
    };
    // splitmix64's finaliser, then Lemire's multiply-shift onto [0, size) (size need not be a
    // power of two, so the table is sized to the load and no further).
    std::size_t home(const Node* n) const {
        std::uint64_t h = reinterpret_cast<std::uintptr_t>(n);
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebULL;
        h ^= h >> 31;
        return static_cast<std::size_t>((static_cast<U128>(h) * slots_.size()) >> 64);
    }
    Entry& probe(const Node* n) {
        std::size_t i = home(n);
        while (slots_[i].node && slots_[i].node != n)
            i = i + 1 == slots_.size() ? 0 : i + 1;
        return slots_[i];
    }
    void grow() {
        std::vector<Entry> old(slots_.size() * 2);
        old.swap(slots_);
        for (const Entry& e : old)
            if (e.node) probe(e.node) = e;
    }
    std::vector<Entry> slots_;
    std::size_t count_ = 0;
};

} // namespace

Tape Tape::compile(const Set& s) {
    // Pass 1: every distinct node once, children before parents, root last (detail::postOrder,
    // with the node index as its visited set), so that pass 2 can reserve the clauses and terms
    // exactly: a vector grown by doubling would keep up to twice the map's tape for the map's life.
    const std::size_t live = liveNodeCount();
    NodeIndex index(live);
    std::vector<const Node*> order;
    order.reserve(live); // the same bound
    std::size_t termCount = 0;
    detail::postOrder(
        s.node().get(),
        [&](const Node* n) {
            if (!index.insert(n)) return false;
            if (n->op() == Op::Flat) termCount += n->terms().size();
            return true;
        },
        [&](const Node* n) { order.push_back(n); });
    TapeBuilder builder;
    builder.clauses.reserve(order.size());
    builder.terms.reserve(termCount);
    for (const Node* n : order) {
        Clause c{};
        c.op = n->op();
        switch (n->op()) {
        case Op::Constant: // interned by value bits already: no deduplication needed
            c.imm = n->value();
            break;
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
            c.a = index[n->a().get()];
            if (n->op() == Op::Pow)
                c.b = n->exponent();
            else if (detail::isBinary(n->op()))
                c.b = index[n->b().get()];
        }
        index[n] = builder.push(c);
    }
    // One clause per distinct node, in order: the root is the last clause, as finish() needs.
    order = {};
    index = NodeIndex(0);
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
