#include "orienteer/kernel/serialize.hpp"

#include "dag.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace orienteer::kernel {
namespace {

constexpr char kMagic[8] = {'O', 'r', 'n', 't', 'S', 'e', 't', '\n'};
constexpr char kEnd[4] = {'E', 'N', 'D', '\n'};
constexpr std::uint32_t kMaxNameLength = 1u << 16;

class Writer {
  public:
    explicit Writer(std::ostream& os) : os_(os) {}
    void bytes(const void* p, std::size_t n) { os_.write(static_cast<const char*>(p), n); }
    void u8(std::uint8_t v) { bytes(&v, 1); }
    void u32(std::uint32_t v) {
        unsigned char b[4];
        for (int i = 0; i < 4; ++i)
            b[i] = static_cast<unsigned char>(v >> (8 * i));
        bytes(b, 4);
    }
    void f64(double v) {
        auto u = std::bit_cast<std::uint64_t>(v);
        unsigned char b[8];
        for (int i = 0; i < 8; ++i)
            b[i] = static_cast<unsigned char>(u >> (8 * i));
        bytes(b, 8);
    }

  private:
    std::ostream& os_;
};

class Reader {
  public:
    explicit Reader(std::istream& is) : is_(is) {}
    void bytes(void* p, std::size_t n, const char* what) {
        is_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
        if (static_cast<std::size_t>(is_.gcount()) != n)
            fail(std::string("truncated set stream: expected ") + what + " at byte " +
                 std::to_string(offset_ + static_cast<std::size_t>(is_.gcount())));
        offset_ += n;
    }
    std::uint8_t u8(const char* what) {
        unsigned char b;
        bytes(&b, 1, what);
        return b;
    }
    std::uint32_t u32(const char* what) {
        unsigned char b[4];
        bytes(b, 4, what);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i)
            v |= std::uint32_t(b[i]) << (8 * i);
        return v;
    }
    double f64(const char* what) {
        unsigned char b[8];
        bytes(b, 8, what);
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i)
            v |= std::uint64_t(b[i]) << (8 * i);
        return std::bit_cast<double>(v);
    }
    std::size_t offset() const { return offset_; }
    [[noreturn]] static void fail(const std::string& message) { throw FormatError(message); }

  private:
    std::istream& is_;
    std::size_t offset_ = 0;
};

// A parsed node before any Set is built (so garbage creates no dimensions or nodes).
struct RawNode {
    Op op;
    double value = 0;
    std::uint32_t exponent = 0, a = 0, b = 0;
    std::vector<std::pair<std::uint32_t, double>> terms;
};

} // namespace

void writeSet(std::ostream& os, const Set& s) {
    std::vector<const Node*> order = detail::topologicalOrder(s.node().get());
    std::vector<Dimension> dims;
    std::unordered_map<std::uint32_t, std::uint32_t> dimRef;
    auto ref = [&](Dimension d) {
        auto [it, inserted] = dimRef.emplace(d.index(), static_cast<std::uint32_t>(dims.size()));
        if (inserted) dims.push_back(d);
        return it->second;
    };
    for (const Node* n : order)
        if (n->op() == Op::Flat || n->op() == Op::Var)
            for (const FlatTerm& t : n->terms())
                ref(t.dim);

    Writer w(os);
    w.bytes(kMagic, sizeof kMagic);
    w.u32(kSetFormatVersion);
    w.u32(static_cast<std::uint32_t>(dims.size()));
    for (Dimension d : dims) {
        std::string name = d.name();
        w.u32(static_cast<std::uint32_t>(name.size()));
        w.bytes(name.data(), name.size());
    }
    std::unordered_map<const Node*, std::uint32_t> index;
    w.u32(static_cast<std::uint32_t>(order.size()));
    for (const Node* n : order) {
        w.u8(static_cast<std::uint8_t>(n->op()));
        switch (n->op()) {
        case Op::Constant:
            w.f64(n->value());
            break;
        case Op::Var:
            w.u32(ref(n->var()));
            break;
        case Op::Flat:
            w.u32(static_cast<std::uint32_t>(n->terms().size()));
            for (const FlatTerm& t : n->terms()) {
                w.u32(ref(t.dim));
                w.f64(t.coefficient);
            }
            w.f64(n->value());
            break;
        case Op::Pow:
            w.u32(n->exponent());
            w.u32(index.at(n->a().get()));
            break;
        default:
            w.u32(index.at(n->a().get()));
            if (detail::isBinary(n->op())) w.u32(index.at(n->b().get()));
        }
        index.emplace(n, static_cast<std::uint32_t>(index.size()));
    }
    w.bytes(kEnd, sizeof kEnd);
    if (!os) throw std::runtime_error("writeSet: the output stream failed");
}

Set readSet(std::istream& is) {
    Reader r(is);
    char magic[8];
    r.bytes(magic, sizeof magic, "the magic \"OrntSet\"");
    if (std::memcmp(magic, kMagic, sizeof magic) != 0)
        Reader::fail("not an Orienteer set stream: bad magic (expected \"OrntSet\")");
    std::uint32_t version = r.u32("the format version");
    if (version == 0 || version > kSetFormatVersion)
        Reader::fail("set stream version " + std::to_string(version) +
                     " is not supported (this program reads version " +
                     std::to_string(kSetFormatVersion) + " or earlier)");

    std::uint32_t dimCount = r.u32("the dimension count");
    std::vector<std::string> names;
    std::unordered_set<std::string> seen;
    for (std::uint32_t i = 0; i < dimCount; ++i) {
        std::uint32_t length = r.u32("a dimension name length");
        if (length == 0 || length > kMaxNameLength)
            Reader::fail("dimension " + std::to_string(i) + ": name length " +
                         std::to_string(length) + " is not in 1.." +
                         std::to_string(kMaxNameLength));
        std::string name(length, '\0');
        r.bytes(name.data(), length, "a dimension name");
        if (!seen.insert(name).second)
            Reader::fail("dimension " + std::to_string(i) + ": name '" + name +
                         "' appears twice in the dimension table");
        names.push_back(std::move(name));
    }

    std::uint32_t nodeCount = r.u32("the node count");
    if (nodeCount == 0) Reader::fail("set stream has no nodes");
    std::vector<RawNode> raw;
    raw.reserve(std::min<std::uint32_t>(nodeCount, 1u << 16));
    auto child = [&](std::uint32_t node) {
        std::uint32_t c = r.u32("a child index");
        if (c >= node)
            Reader::fail("node " + std::to_string(node) + ": child index " + std::to_string(c) +
                         " out of range (must refer to one of the " + std::to_string(node) +
                         " earlier nodes)");
        return c;
    };
    auto dimension = [&](std::uint32_t node) {
        std::uint32_t d = r.u32("a dimension reference");
        if (d >= dimCount)
            Reader::fail("node " + std::to_string(node) + ": dimension reference " +
                         std::to_string(d) + " out of range (" + std::to_string(dimCount) +
                         " dimensions)");
        return d;
    };
    for (std::uint32_t i = 0; i < nodeCount; ++i) {
        std::uint8_t code = r.u8("an opcode");
        if (code > static_cast<std::uint8_t>(Op::Max))
            Reader::fail("node " + std::to_string(i) + ": bad opcode " + std::to_string(code));
        RawNode n;
        n.op = static_cast<Op>(code);
        switch (n.op) {
        case Op::Constant:
            n.value = r.f64("a constant");
            break;
        case Op::Var:
            n.a = dimension(i);
            break;
        case Op::Flat: {
            std::uint32_t count = r.u32("a flat's term count");
            if (count == 0 || count > dimCount)
                Reader::fail("node " + std::to_string(i) + ": flat term count " +
                             std::to_string(count) + " is not in 1.." + std::to_string(dimCount));
            double norm2 = 0;
            std::unordered_set<std::uint32_t> used;
            for (std::uint32_t k = 0; k < count; ++k) {
                std::uint32_t d = dimension(i);
                double c = r.f64("a flat coefficient");
                if (!used.insert(d).second)
                    Reader::fail("node " + std::to_string(i) + ": flat names dimension '" +
                                 names[d] + "' twice");
                if (!std::isfinite(c) || c == 0)
                    Reader::fail("node " + std::to_string(i) +
                                 ": flat coefficient must be finite and non-zero");
                norm2 += c * c;
                n.terms.emplace_back(d, c);
            }
            n.value = r.f64("a flat offset");
            if (!std::isfinite(n.value))
                Reader::fail("node " + std::to_string(i) + ": flat offset is not finite");
            if (std::abs(std::sqrt(norm2) - 1) > 1e-12)
                Reader::fail("node " + std::to_string(i) + ": flat normal is not of unit length");
            break;
        }
        case Op::Pow:
            n.exponent = r.u32("an exponent");
            n.a = child(i);
            break;
        default:
            n.a = child(i);
            if (detail::isBinary(n.op)) n.b = child(i);
        }
        raw.push_back(std::move(n));
    }
    char end[4];
    r.bytes(end, sizeof end, "the end marker \"END\"");
    if (std::memcmp(end, kEnd, sizeof end) != 0)
        Reader::fail("set stream: missing end marker \"END\" at byte " +
                     std::to_string(r.offset() - sizeof end));

    // Build. Leaves are interned as stored (bit-exact); operators go through the factories,
    // which return the stored node for a stream written from canonical nodes.
    std::vector<Dimension> dims;
    for (const std::string& name : names)
        dims.push_back(Dimension::named(name));
    std::vector<Set> sets;
    sets.reserve(raw.size());
    for (const RawNode& n : raw) {
        auto A = [&] { return sets[n.a]; };
        auto B = [&] { return sets[n.b]; };
        switch (n.op) {
        case Op::Constant:
            sets.push_back(Set::constant(n.value));
            break;
        case Op::Var:
            sets.push_back(Set::var(dims[n.a]));
            break;
        case Op::Flat: {
            std::vector<FlatTerm> terms;
            for (auto [d, c] : n.terms)
                terms.push_back({dims[d], c});
            std::sort(terms.begin(), terms.end(),
                      [](const FlatTerm& x, const FlatTerm& y) { return x.dim < y.dim; });
            sets.emplace_back(
                detail::intern(Op::Flat, n.value, 0, std::move(terms), nullptr, nullptr));
            break;
        }
        default: // every operator: children are built already (topological order)
            sets.push_back(
                detail::applyOp(n.op, A(), detail::isUnary(n.op) ? Set() : B(), n.exponent));
            break;
        }
    }
    return sets.back();
}

} // namespace orienteer::kernel
