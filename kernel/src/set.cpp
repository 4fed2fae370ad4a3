#include "orienteer/kernel/set.hpp"

#include "dag.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <vector>

namespace orienteer::kernel {
namespace {

std::size_t mix(std::size_t h, std::size_t v) {
    // boost::hash_combine with a 64-bit golden ratio
    return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}
std::size_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

} // namespace

Node::Node(Op op, double value, unsigned exponent, std::vector<FlatTerm> terms, NodePtr a,
           NodePtr b)
    : value_(value), a_(std::move(a)), b_(std::move(b)), exponent_(exponent),
      termCount_(static_cast<std::uint16_t>(terms.size())), op_(op) {
    if (terms.size() > 0xffff)
        throw std::invalid_argument("Set: a flat of more than 65535 dimensions");
    if (!terms.empty()) {
        auto* p = static_cast<FlatTerm*>(::operator new(terms.size() * sizeof(FlatTerm)));
        std::uninitialized_copy(terms.begin(), terms.end(), p);
        terms_.reset(p);
    }
    std::size_t h = mix(static_cast<std::size_t>(op) + 1, bits(value));
    h = mix(h, exponent);
    for (const FlatTerm& t : this->terms())
        h = mix(mix(h, t.dim.index()), bits(t.coefficient));
    if (a_) h = mix(h, a_->hash());
    if (b_) h = mix(h, b_->hash());
    hash_ = h;
}
static_assert(sizeof(void*) != 8 || sizeof(Node) <= 80,
              "with its control block, one 112-byte chunk");

// The process-wide hash-consing table: open addressing with linear probing over slots that hold
// one raw pointer each (the node keeps its hash and its own weak reference, from which a new
// reference is handed out); deletion shifts later slots back (no tombstones). A node's destructor
// erases its slot under the lock before anything of it is destroyed, so a raw pointer found in
// the table is readable while locked. (One slot is 8 bytes where a {hash, pointer, weak_ptr} slot
// was 32: the table, 2 to 4 slots per live node, was the largest single part of a big map's build.)
// Entries are weak: the table holds no reference, so a node lives exactly as long as some Set
// holds it, and equal subtrees built while one is alive are that one node. The slot array grows
// at half full and halves below an eighth full (no smaller than kMinSlots), so a long-running
// process keeps no table sized for the largest map it ever built.
struct NodeTable {
    static constexpr std::size_t kMinSlots = 1024;
    std::mutex mutex;
    std::vector<const Node*> slots = std::vector<const Node*>(kMinSlots, nullptr);
    std::size_t used = 0;

    static NodeTable& instance() {
        static NodeTable* table = new NodeTable; // never destroyed: static Sets may outlive it
        return *table;
    }

    // splitmix64's finaliser: the structural hash's low bits pick the slot.
    static std::size_t spread(std::size_t h) {
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebULL;
        return h ^ (h >> 31);
    }
    std::size_t mask() const { return slots.size() - 1; }

    static bool equal(const Node& x, const Node& y) {
        if (x.op_ != y.op_ || x.exponent_ != y.exponent_ || !sameBits(x.value_, y.value_) ||
            x.a_ != y.a_ || x.b_ != y.b_ || x.termCount_ != y.termCount_)
            return false;
        for (std::size_t i = 0; i < x.termCount_; ++i)
            if (x.terms_[i].dim != y.terms_[i].dim ||
                !sameBits(x.terms_[i].coefficient, y.terms_[i].coefficient))
                return false;
        return true;
    }

    void rehash(std::size_t size) {
        std::vector<const Node*> old(size, nullptr);
        old.swap(slots);
        for (const Node* raw : old)
            if (raw) {
                std::size_t i = spread(raw->hash_) & mask();
                while (slots[i])
                    i = (i + 1) & mask();
                slots[i] = raw;
            }
    }

    void insert(Node* raw) {
        raw->interned_ = true;
        if (2 * (used + 1) > slots.size()) rehash(slots.size() * 2);
        std::size_t i = spread(raw->hash_) & mask();
        while (slots[i])
            i = (i + 1) & mask();
        slots[i] = raw;
        ++used;
    }

    void erase(const Node* node) {
        std::size_t i = spread(node->hash_) & mask();
        while (slots[i] && slots[i] != node)
            i = (i + 1) & mask();
        if (!slots[i]) return;
        // Backward-shift deletion: move later members of the cluster into the hole when their
        // home slot is not strictly between the hole and themselves.
        std::size_t hole = i;
        for (std::size_t j = (i + 1) & mask(); slots[j]; j = (j + 1) & mask()) {
            const std::size_t home = spread(slots[j]->hash_) & mask();
            const bool between =
                hole <= j ? (hole < home && home <= j) : (hole < home || home <= j);
            if (between) continue;
            slots[hole] = slots[j];
            hole = j;
        }
        slots[hole] = nullptr;
        --used;
        if (slots.size() > kMinSlots && 8 * used < slots.size()) rehash(slots.size() / 2);
    }

    // Releasing a node releases its children from its destructor, which would recurse once per
    // level of a deep DAG (a chain of 10^5 sums). Up to kDepth levels it does; below that the
    // children wait in a per-thread list that the outermost release drains. The list's storage
    // lives only while a drain needs it, and the thread-locals are trivially destructible, so
    // static Sets may be released at exit in any order.
    static constexpr unsigned kDepth = 128;
    static inline constinit thread_local unsigned depth = 0;
    static inline constinit thread_local bool draining = false;
    static inline constinit thread_local NodePtr* deferred = nullptr;
    static inline constinit thread_local std::size_t deferredSize = 0, deferredCapacity = 0;

    static void defer(NodePtr& p) {
        if (deferredSize == deferredCapacity) {
            const std::size_t capacity = std::max<std::size_t>(64, 2 * deferredCapacity);
            auto* grown = static_cast<NodePtr*>(::operator new(capacity * sizeof(NodePtr)));
            for (std::size_t i = 0; i < deferredSize; ++i) {
                new (grown + i) NodePtr(std::move(deferred[i]));
                deferred[i].~NodePtr();
            }
            ::operator delete(deferred);
            deferred = grown;
            deferredCapacity = capacity;
        }
        new (deferred + deferredSize++) NodePtr(std::move(p));
    }

    static void releaseChildren(NodePtr& a, NodePtr& b) {
        ++depth;
        for (NodePtr* p : {&a, &b})
            if (*p) {
                if (depth < kDepth)
                    p->reset(); // may run the child's destructor, one level deeper
                else
                    defer(*p);
            }
        --depth;
        if (depth > 0 || draining || deferredSize == 0) return;
        draining = true;
        while (deferredSize > 0) {
            NodePtr p = std::move(deferred[deferredSize - 1]);
            deferred[--deferredSize].~NodePtr();
            p.reset(); // may defer more
        }
        ::operator delete(deferred);
        deferred = nullptr;
        deferredCapacity = 0;
        draining = false;
    }
};

Node::~Node() {
    if (interned_) {
        // Under the lock, a node found in the table is readable: its destructor waits here
        // before anything of it is destroyed, and its weak reference no longer locks.
        NodeTable& t = NodeTable::instance();
        std::lock_guard lock(t.mutex);
        t.erase(this);
    }
    NodeTable::releaseChildren(a_, b_);
}

namespace detail {

NodePtr intern(Op op, double value, unsigned exponent, std::vector<FlatTerm> terms, NodePtr a,
               NodePtr b) {
    auto candidate =
        std::make_shared<Node>(op, value, exponent, std::move(terms), std::move(a), std::move(b));
    NodeTable& t = NodeTable::instance();
    NodePtr found;
    {
        std::lock_guard lock(t.mutex);
        const std::size_t h = candidate->hash();
        for (std::size_t i = NodeTable::spread(h) & t.mask(); t.slots[i]; i = (i + 1) & t.mask()) {
            const Node* s = t.slots[i];
            if (s->hash() != h || !NodeTable::equal(*s, *candidate)) continue;
            found = s->weak_from_this().lock(); // empty only while its destructor waits
            if (found) break;
        }
        if (!found) {
            t.insert(candidate.get());
            found = std::move(candidate);
        }
    }
    return found; // `candidate`, if unused, is destroyed here, outside the lock
}

std::vector<const Node*> topologicalOrder(const Node* root) {
    // Visited set: open addressing over pointers (a std::unordered_set allocated per insert and
    // was a tenth of a precise-map build).
    std::vector<const Node*> seen(64, nullptr);
    std::size_t count = 0;
    auto slot = [](const Node* n, std::size_t mask) {
        return NodeTable::spread(reinterpret_cast<std::uintptr_t>(n)) & mask;
    };
    auto insert = [&](const Node* n) {
        if (2 * (count + 1) > seen.size()) {
            std::vector<const Node*> old(seen.size() * 2, nullptr);
            old.swap(seen);
            for (const Node* x : old)
                if (x) {
                    std::size_t i = slot(x, seen.size() - 1);
                    while (seen[i])
                        i = (i + 1) & (seen.size() - 1);
                    seen[i] = x;
                }
        }
        const std::size_t mask = seen.size() - 1;
        std::size_t i = slot(n, mask);
        while (seen[i]) {
            if (seen[i] == n) return false;
            i = (i + 1) & mask;
        }
        seen[i] = n;
        ++count;
        return true;
    };
    std::vector<const Node*> order;
    postOrder(root, insert, [&](const Node* n) { order.push_back(n); });
    return order;
}

const char* opName(Op op) {
    switch (op) {
    case Op::Constant:
        return "constant";
    case Op::Var:
        return "var";
    case Op::Flat:
        return "flat";
    case Op::Neg:
        return "neg";
    case Op::Abs:
        return "abs";
    case Op::Sin:
        return "sin";
    case Op::Cos:
        return "cos";
    case Op::Sqrt:
        return "sqrt";
    case Op::Ssqrt:
        return "ssqrt";
    case Op::Pow:
        return "pow";
    case Op::Add:
        return "add";
    case Op::Sub:
        return "sub";
    case Op::Mul:
        return "mul";
    case Op::Div:
        return "div";
    case Op::Min:
        return "min";
    case Op::Max:
        return "max";
    }
    return "?";
}

} // namespace detail

namespace {

Set unary(Op op, const Set& a, unsigned exponent = 0) {
    return Set(detail::intern(op, 0.0, exponent, {}, a.node(), nullptr));
}

// Canonical operand order for commutative operators, so a|b and b|a are one node.
std::pair<NodePtr, NodePtr> ordered(const Set& a, const Set& b) {
    const NodePtr &x = a.node(), &y = b.node();
    if (x->hash() < y->hash() || (x->hash() == y->hash() && x.get() < y.get())) return {x, y};
    return {y, x};
}

Set binary(Op op, const Set& a, const Set& b) {
    bool commutative = op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max;
    auto [x, y] = commutative ? ordered(a, b) : std::pair{a.node(), b.node()};
    return Set(detail::intern(op, 0.0, 0, {}, std::move(x), std::move(y)));
}

double constValue(const Set& s) {
    return s.node()->value();
}

Set flatWithOffset(const Node& f, double offset) {
    std::vector<FlatTerm> terms(f.terms().begin(), f.terms().end());
    return Set(detail::intern(Op::Flat, offset, 0, std::move(terms), nullptr, nullptr));
}

// Union / intersection with a constant operand, by the identities of thesis §3.2.10: a
// constant is SOLID (negative) or AIR (positive) everywhere, so anything ∪ SOLID is that SOLID,
// anything ∪ AIR is itself, anything ∩ AIR is that AIR and anything ∩ SOLID is itself. These
// preserve membership everywhere, not the potential value (a zero constant is left alone).
Set boolean(Op op, const Set& a, const Set& b) {
    if (a == b) return a;
    if (a.isConstant() && b.isConstant())
        return Set::constant(op == Op::Min ? std::min(constValue(a), constValue(b))
                                           : std::max(constValue(a), constValue(b)));
    for (int i = 0; i < 2; ++i) {
        const Set& c = i == 0 ? a : b;
        const Set& other = i == 0 ? b : a;
        if (!c.isConstant() || constValue(c) == 0 || std::isnan(constValue(c))) continue;
        bool solid = constValue(c) < 0;
        if (op == Op::Min) return solid ? c : other;
        return solid ? other : c;
    }
    return binary(op, a, b);
}

} // namespace

Set::Set() : Set(constant(0.0)) {}
Set::Set(NodePtr node) : node_(std::move(node)) {
    if (!node_) throw std::invalid_argument("Set: null node");
}

Set Set::constant(double value) {
    return Set(detail::intern(Op::Constant, value, 0, {}, nullptr, nullptr));
}
Set Set::all() {
    return constant(-1.0);
}
Set Set::none() {
    return constant(1.0);
}

Set Set::var(Dimension d) {
    return Set(detail::intern(Op::Var, 0.0, 0, {FlatTerm{d, 1.0}}, nullptr, nullptr));
}

Set Set::flat(std::vector<FlatTerm> normal, double offset) {
    std::sort(normal.begin(), normal.end(),
              [](const FlatTerm& x, const FlatTerm& y) { return x.dim < y.dim; });
    std::vector<FlatTerm> merged;
    for (const FlatTerm& t : normal) {
        if (!std::isfinite(t.coefficient))
            throw std::invalid_argument("Set::flat: non-finite coefficient for dimension " +
                                        t.dim.name());
        if (!merged.empty() && merged.back().dim == t.dim)
            merged.back().coefficient += t.coefficient;
        else
            merged.push_back(t);
    }
    std::erase_if(merged, [](const FlatTerm& t) { return t.coefficient == 0.0; });
    if (merged.empty()) throw std::invalid_argument("Set::flat: zero normal");
    if (!std::isfinite(offset)) throw std::invalid_argument("Set::flat: non-finite offset");
    double scale = 0;
    for (const FlatTerm& t : merged)
        scale = std::max(scale, std::abs(t.coefficient));
    double sum = 0;
    for (const FlatTerm& t : merged)
        sum += (t.coefficient / scale) * (t.coefficient / scale);
    double norm = scale * std::sqrt(sum);
    for (FlatTerm& t : merged)
        t.coefficient /= norm;
    std::erase_if(merged, [](const FlatTerm& t) { return t.coefficient == 0.0; });
    return Set(detail::intern(Op::Flat, offset / norm, 0, std::move(merged), nullptr, nullptr));
}

Set operator|(const Set& a, const Set& b) {
    return boolean(Op::Min, a, b);
}
Set operator&(const Set& a, const Set& b) {
    return boolean(Op::Max, a, b);
}
Set operator!(const Set& a) {
    return -a;
}

namespace {
Set balanced(std::span<const Set> sets, bool isUnion) {
    if (sets.empty()) return isUnion ? Set::none() : Set::all();
    if (sets.size() == 1) return sets[0];
    std::size_t half = sets.size() / 2;
    Set l = balanced(sets.first(half), isUnion), r = balanced(sets.subspan(half), isUnion);
    return isUnion ? (l | r) : (l & r);
}
} // namespace

Set Set::unite(std::span<const Set> sets) {
    return balanced(sets, true);
}
Set Set::intersect(std::span<const Set> sets) {
    return balanced(sets, false);
}
Set difference(const Set& a, const Set& b) {
    return a & !b;
}
Set symmetricDifference(const Set& a, const Set& b) {
    return difference(a, b) | difference(b, a);
}

Set operator+(const Set& a, const Set& b) {
    if (a.isConstant() && b.isConstant()) return Set::constant(constValue(a) + constValue(b));
    if (a.isConstant() && constValue(a) == 0) return b;
    if (b.isConstant() && constValue(b) == 0) return a;
    // Adding a constant to a halfspace moves its offset (thesis §3.2.4).
    if (a.op() == Op::Flat && b.isConstant())
        return flatWithOffset(*a.node(), a.node()->value() + constValue(b));
    if (b.op() == Op::Flat && a.isConstant())
        return flatWithOffset(*b.node(), b.node()->value() + constValue(a));
    return binary(Op::Add, a, b);
}

Set operator-(const Set& a, const Set& b) {
    if (a.isConstant() && b.isConstant()) return Set::constant(constValue(a) - constValue(b));
    if (b.isConstant() && constValue(b) == 0) return a;
    if (a.isConstant() && constValue(a) == 0) return -b;
    if (a.op() == Op::Flat && b.isConstant())
        return flatWithOffset(*a.node(), a.node()->value() - constValue(b));
    return binary(Op::Sub, a, b);
}

Set operator*(const Set& a, const Set& b) {
    if (a.isConstant() && b.isConstant()) return Set::constant(constValue(a) * constValue(b));
    for (int i = 0; i < 2; ++i) {
        const Set& c = i == 0 ? a : b;
        const Set& other = i == 0 ? b : a;
        if (!c.isConstant()) continue;
        if (constValue(c) == 1) return other;
        if (constValue(c) == -1) return -other;
        // 0 · x = 0 (x is finite wherever a set is meaningfully evaluated)
        if (constValue(c) == 0) return c;
    }
    return binary(Op::Mul, a, b);
}

Set operator/(const Set& a, const Set& b) {
    if (a.isConstant() && b.isConstant()) return Set::constant(constValue(a) / constValue(b));
    if (b.isConstant() && constValue(b) == 1) return a;
    if (b.isConstant() && constValue(b) == -1) return -a;
    return binary(Op::Div, a, b);
}

Set operator-(const Set& a) {
    if (a.isConstant()) return Set::constant(-constValue(a));
    if (a.op() == Op::Neg) return Set(a.node()->a());
    if (a.op() == Op::Flat) {
        // The complement of a halfspace is the halfspace with negated normal and offset.
        std::vector<FlatTerm> terms(a.node()->terms().begin(), a.node()->terms().end());
        for (FlatTerm& t : terms)
            t.coefficient = -t.coefficient;
        return Set(
            detail::intern(Op::Flat, -a.node()->value(), 0, std::move(terms), nullptr, nullptr));
    }
    return unary(Op::Neg, a);
}

Set abs(const Set& a) {
    if (a.isConstant()) return Set::constant(std::abs(constValue(a)));
    if (a.op() == Op::Abs) return a;
    if (a.op() == Op::Neg) return abs(Set(a.node()->a()));
    return unary(Op::Abs, a);
}

Set sin(const Set& a) {
    if (a.isConstant()) return Set::constant(std::sin(constValue(a)));
    return unary(Op::Sin, a);
}
Set cos(const Set& a) {
    if (a.isConstant()) return Set::constant(std::cos(constValue(a)));
    return unary(Op::Cos, a);
}
Set sqrt(const Set& a) {
    if (a.isConstant()) return Set::constant(std::sqrt(constValue(a)));
    return unary(Op::Sqrt, a);
}
Set ssqrt(const Set& a) {
    if (a.isConstant()) return Set::constant(detail::ssqrtValue(constValue(a)));
    return unary(Op::Ssqrt, a);
}
Set pow(const Set& a, unsigned exponent) {
    if (exponent == 0) return Set::constant(1.0);
    if (exponent == 1) return a;
    if (a.isConstant()) return Set::constant(detail::powInt(constValue(a), exponent));
    return unary(Op::Pow, a, exponent);
}

std::size_t liveNodeCount() {
    NodeTable& t = NodeTable::instance();
    std::lock_guard lock(t.mutex);
    return t.used;
}

std::size_t Set::nodeCount() const {
    return detail::topologicalOrder(node_.get()).size();
}

std::size_t Set::flatCount() const {
    std::size_t n = 0;
    for (const Node* x : detail::topologicalOrder(node_.get()))
        n += x->op() == Op::Flat;
    return n;
}

std::vector<Dimension> Set::dimensions() const {
    std::vector<Dimension> dims;
    for (const Node* x : detail::topologicalOrder(node_.get()))
        if (x->op() == Op::Flat || x->op() == Op::Var)
            for (const FlatTerm& t : x->terms())
                dims.push_back(t.dim);
    std::sort(dims.begin(), dims.end());
    dims.erase(std::unique(dims.begin(), dims.end()), dims.end());
    return dims;
}

} // namespace orienteer::kernel
