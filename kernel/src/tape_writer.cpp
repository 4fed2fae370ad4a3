#include "orienteer/kernel/tape_writer.hpp"

#include "dag.hpp"
#include "ops.hpp"
#include "tape_builder.hpp"

#include <algorithm>
#include <bit>
#include <unordered_map>
#include <utility>
#include <vector>

namespace orienteer::kernel {

namespace {
using Clause = Tape::Clause;
using Ref = TapeWriter::Ref;
constexpr Ref kUnset = 0xffffffffu;

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
    // splitmix64's finaliser over the running hash and the next field.
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    return h ^ (h >> 31);
}
} // namespace

struct TapeWriter::Impl {
    // A clause while written: 16 bytes, not a Tape::Clause's 32 (no slots yet; the immediate of
    // a constant or flat in `imms`), for finish() copies the clauses into the tape's array while
    // these are still held, and that moment is the build's peak.
    struct Rec {
        std::uint32_t a = 0, b = 0; ///< as Tape::Clause's a and b
        std::uint32_t imm = 0;      ///< Constant, Flat: index into imms
        Op op = Op::Constant;
    };
    static_assert(sizeof(Rec) == 16);
    static bool hasImm(Op op) { return op == Op::Constant || op == Op::Flat; }

    // Clauses in fixed chunks, not one vector grown by doubling: a doubling vector holds up to
    // three times the clauses while it moves them (old and new arrays), which would be the
    // build's peak. 256 clauses (4 KiB) a chunk keeps a small tape's slack small too.
    static constexpr std::size_t kChunk = 256;
    std::vector<std::unique_ptr<Rec[]>> chunks;
    std::size_t count = 0;
    std::vector<double> imms;
    std::vector<Tape::Term> terms;
    std::vector<Dimension> inputs;
    // Open addressing over clause index + 1 (0: empty), a power of two at load ≤ 1/2.
    std::vector<std::uint32_t> table = std::vector<std::uint32_t>(64, 0);

    Rec& at(Ref r) { return chunks[r / kChunk][r % kChunk]; }
    const Rec& at(Ref r) const { return chunks[r / kChunk][r % kChunk]; }
    std::uint64_t immBits(const Rec& c) const {
        return hasImm(c.op) ? std::bit_cast<std::uint64_t>(imms[c.imm]) : 0;
    }

    std::uint32_t row(Dimension d) {
        for (std::size_t i = 0; i < inputs.size(); ++i) // a tape reads a few dimensions
            if (inputs[i] == d) return static_cast<std::uint32_t>(i);
        inputs.push_back(d);
        return static_cast<std::uint32_t>(inputs.size() - 1);
    }

    // Add, Mul, Min and Max match in either operand order: the DAG orders them by node hash,
    // and a node made again after its first one was dropped may hash differently, so one
    // sub-expression appended with two sets can come in both orders (the clause keeps the first).
    static bool commutes(Op op) {
        return op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max;
    }

    std::uint64_t hashOf(const Rec& c) const {
        std::uint64_t h = mix(static_cast<std::uint64_t>(c.op), immBits(c));
        if (commutes(c.op)) return mix(mix(h, std::min(c.a, c.b)), std::max(c.a, c.b));
        if (c.op != Op::Flat) return mix(mix(h, c.a), c.b);
        h = mix(h, c.b);
        for (std::uint32_t i = c.a; i < c.a + c.b; ++i)
            h = mix(mix(h, terms[i].row), std::bit_cast<std::uint64_t>(terms[i].coefficient));
        return h;
    }
    bool same(const Rec& x, const Rec& y) const {
        if (x.op != y.op) return false;
        if (commutes(x.op)) return (x.a == y.a && x.b == y.b) || (x.a == y.b && x.b == y.a);
        if (x.b != y.b || immBits(x) != immBits(y)) return false;
        if (x.op != Op::Flat) return x.a == y.a;
        for (std::uint32_t i = 0; i < x.b; ++i)
            if (terms[x.a + i].row != terms[y.a + i].row ||
                std::bit_cast<std::uint64_t>(terms[x.a + i].coefficient) !=
                    std::bit_cast<std::uint64_t>(terms[y.a + i].coefficient))
                return false;
        return true;
    }
    std::size_t probe(const Rec& c) const {
        std::size_t i = hashOf(c) & (table.size() - 1);
        while (table[i] != 0 && !same(at(table[i] - 1), c))
            i = (i + 1) & (table.size() - 1);
        return i;
    }
    void grow() {
        std::vector<std::uint32_t> old(table.size() * 2, 0);
        old.swap(table);
        for (std::uint32_t e : old)
            if (e != 0) table[probe(at(e - 1))] = e;
    }
    /// The clause equal to c, pushed if new. A constant's or flat's immediate is imms.back() and
    /// a flat's terms are the last c.b terms: both taken back when an equal clause is there.
    Ref intern(const Rec& c) {
        if (2 * (count + 1) > table.size()) grow();
        const std::size_t i = probe(c);
        if (table[i] != 0) {
            if (hasImm(c.op)) imms.pop_back();
            if (c.op == Op::Flat) terms.resize(c.a);
            return table[i] - 1;
        }
        if (count % kChunk == 0) chunks.push_back(std::make_unique<Rec[]>(kChunk));
        at(static_cast<Ref>(count)) = c;
        table[i] = static_cast<std::uint32_t>(++count);
        return static_cast<Ref>(count - 1);
    }
    Ref constant(double value) {
        Rec c;
        c.op = Op::Constant;
        c.imm = static_cast<std::uint32_t>(imms.size());
        imms.push_back(value);
        return intern(c);
    }
    Ref flat(double offset, std::size_t termStart) {
        Rec c;
        c.op = Op::Flat;
        c.a = static_cast<std::uint32_t>(termStart);
        c.b = static_cast<std::uint32_t>(terms.size() - termStart);
        c.imm = static_cast<std::uint32_t>(imms.size());
        imms.push_back(offset);
        return intern(c);
    }
    Ref var(Dimension d) {
        Rec c;
        c.op = Op::Var;
        c.a = row(d);
        return intern(c);
    }
    Ref op(Op op, Ref a, Ref b) {
        Rec c;
        c.op = op;
        c.a = a;
        c.b = b;
        return intern(c);
    }
};

TapeWriter::TapeWriter() : impl_(std::make_unique<Impl>()) {}
TapeWriter::~TapeWriter() = default;
TapeWriter::TapeWriter(TapeWriter&&) noexcept = default;
TapeWriter& TapeWriter::operator=(TapeWriter&&) noexcept = default;

Ref TapeWriter::constant(double value) {
    return impl_->constant(value);
}

Ref TapeWriter::unary(Op op, Ref a, unsigned exponent) {
    return impl_->op(op, a, op == Op::Pow ? exponent : 0); // a tape's Pow keeps it in b
}

Ref TapeWriter::binary(Op op, Ref a, Ref b) {
    return impl_->op(op, a, b);
}

Ref TapeWriter::flatWithOffset(Ref flat, double offset) {
    Impl& m = *impl_;
    const Impl::Rec f = m.at(flat);
    const std::size_t start = m.terms.size();
    for (std::uint32_t i = f.a; i < f.a + f.b; ++i)
        m.terms.push_back(m.terms[i]);
    return m.flat(offset, start);
}

Op TapeWriter::op(Ref r) const {
    return impl_->at(r).op;
}
double TapeWriter::value(Ref r) const {
    const Impl::Rec& c = impl_->at(r);
    return Impl::hasImm(c.op) ? impl_->imms[c.imm] : 0.0;
}
std::size_t TapeWriter::size() const {
    return impl_->count;
}

Ref TapeWriter::append(const Set& s) {
    Impl& m = *impl_;
    // Post-order without recursion, as Tape::compile: a node is marked when first expanded, its
    // clause set once its children have theirs.
    std::unordered_map<const Node*, Ref> clauseOf;
    std::vector<std::pair<const Node*, bool>> stack{{s.node().get(), false}};
    while (!stack.empty()) {
        auto [n, expanded] = stack.back();
        stack.pop_back();
        if (!expanded) {
            if (!clauseOf.try_emplace(n, kUnset).second) continue;
            stack.emplace_back(n, true);
            if (n->b()) stack.emplace_back(n->b().get(), false);
            if (n->a()) stack.emplace_back(n->a().get(), false);
            continue;
        }
        Ref r = kUnset;
        switch (n->op()) {
        case Op::Constant:
            r = constant(n->value());
            break;
        case Op::Var:
            r = m.var(n->var());
            break;
        case Op::Flat: {
            const std::size_t start = m.terms.size();
            for (const FlatTerm& t : n->terms())
                m.terms.push_back({m.row(t.dim), t.coefficient});
            r = m.flat(n->value(), start);
            break;
        }
        default:
            r = detail::isUnary(n->op())
                    ? unary(n->op(), clauseOf.at(n->a().get()), n->exponent())
                    : binary(n->op(), clauseOf.at(n->a().get()), clauseOf.at(n->b().get()));
        }
        clauseOf[n] = r;
    }
    return clauseOf.at(s.node().get());
}

Ref TapeWriter::append(const Tape& t) {
    Impl& m = *impl_;
    const auto clauses = t.clauses();
    const auto inputs = t.inputs();
    const auto terms = t.terms();
    std::vector<Ref> ref(clauses.size());
    for (std::size_t k = 0; k < clauses.size(); ++k) {
        const Clause& c = clauses[k];
        switch (c.op) {
        case Op::Constant:
            ref[k] = constant(c.imm);
            break;
        case Op::Var:
            ref[k] = m.var(inputs[c.a]);
            break;
        case Op::Flat: {
            const std::size_t start = m.terms.size();
            for (std::uint32_t i = c.a; i < c.a + c.b; ++i)
                m.terms.push_back({m.row(inputs[terms[i].row]), terms[i].coefficient});
            ref[k] = m.flat(c.imm, start);
            break;
        }
        default:
            ref[k] = detail::isUnary(c.op) ? unary(c.op, ref[c.a], c.op == Op::Pow ? c.b : 0)
                                           : binary(c.op, ref[c.a], ref[c.b]);
        }
    }
    return ref.back();
}

namespace {
template <class T> void release(std::vector<T>& v) {
    std::vector<T>().swap(v); // v = {} would keep the capacity
}
} // namespace

Tape TapeWriter::finish(Ref root) {
    Impl& m = *impl_;
    release(m.table);
    // What the root reaches: operands are earlier clauses, so one backward pass.
    std::vector<std::uint8_t> live(root + 1, 0);
    live[root] = 1;
    std::size_t liveCount = 0, liveTerms = 0;
    for (std::size_t k = root + 1; k-- > 0;) {
        if (!live[k]) continue;
        const Impl::Rec& c = m.at(static_cast<Ref>(k));
        ++liveCount;
        if (c.op == Op::Flat) liveTerms += c.b;
        const int ar = detail::arity(c.op);
        if (ar >= 1) live[c.a] = 1;
        if (ar >= 2) live[c.b] = 1;
    }
    // The tape's arrays are reserved exactly and filled while the writer's are freed as they
    // are read: terms first (the writer's go before the clauses' array is taken), then the
    // clauses chunk by chunk. A flat's terms land in clause order, so its new first term is the
    // running count, the same in both passes.
    TapeBuilder b;
    b.terms.reserve(liveTerms);
    for (std::size_t k = 0; k <= root; ++k) {
        const Impl::Rec& r = m.at(static_cast<Ref>(k));
        if (live[k] && r.op == Op::Flat)
            b.terms.insert(b.terms.end(), m.terms.begin() + r.a, m.terms.begin() + r.a + r.b);
    }
    release(m.terms);
    // Clause numbers change only when some clause is dropped.
    std::vector<std::uint32_t> renumber;
    if (liveCount != std::size_t{root} + 1) renumber.assign(root + 1, detail::kNone);
    b.clauses.reserve(liveCount);
    std::uint32_t nextTerm = 0;
    for (std::size_t k = 0; k <= root; ++k) {
        if (live[k]) {
            const Impl::Rec& r = m.at(static_cast<Ref>(k));
            Clause c{};
            c.op = r.op;
            c.a = r.a;
            c.b = r.b;
            if (Impl::hasImm(r.op)) c.imm = m.imms[r.imm];
            if (c.op == Op::Flat) {
                c.a = nextTerm;
                nextTerm += c.b;
            }
            const int ar = detail::arity(c.op);
            if (!renumber.empty()) {
                if (ar >= 1) c.a = renumber[c.a];
                if (ar >= 2) c.b = renumber[c.b];
            }
            const Ref n = b.push(c);
            if (!renumber.empty()) renumber[k] = n;
        }
        if ((k + 1) % Impl::kChunk == 0) m.chunks[k / Impl::kChunk].reset();
    }
    release(live);
    release(renumber);
    b.inputs = std::move(m.inputs);
    *impl_ = Impl{};
    return b.finish(); // the root is the last clause pushed: what it reaches is all there is
}

} // namespace orienteer::kernel
