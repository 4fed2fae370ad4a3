#include "orienteer/kernel/disjunctive.hpp"

#include <algorithm>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace orienteer::kernel {
namespace {

using Product = std::vector<Set>;
using FormPtr = std::shared_ptr<const DisjunctiveForm>;

/// Order-independent identity of a product, for removing duplicates.
std::vector<const Node*> key(const Product& p) {
    std::vector<const Node*> k;
    k.reserve(p.size());
    for (const Set& s : p)
        k.push_back(s.node().get());
    std::sort(k.begin(), k.end());
    return k;
}

class Builder {
  public:
    explicit Builder(std::size_t maxProducts) : max_(maxProducts) {}

    FormPtr run(const Set& s, bool negated) {
        const auto memoKey = std::pair{s.node().get(), negated};
        if (auto it = memo_.find(memoKey); it != memo_.end()) return it->second;
        FormPtr result = build(s, negated);
        memo_.emplace(memoKey, result);
        return result;
    }

  private:
    struct PairHash {
        std::size_t operator()(const std::pair<const Node*, bool>& k) const {
            return std::hash<const Node*>()(k.first) * 2 + k.second;
        }
    };

    FormPtr build(const Set& s, bool negated) {
        const Node& n = *s.node();
        switch (n.op()) {
        case Op::Neg:
            return run(Set(n.a()), !negated);
        case Op::Min:
        case Op::Max: {
            // De Morgan: under a complement, union and intersection swap.
            const bool isUnion = (n.op() == Op::Min) != negated;
            FormPtr a = run(Set(n.a()), negated), b = run(Set(n.b()), negated);
            return isUnion ? unite(*a, *b) : intersect(*a, *b);
        }
        default:
            break;
        }
        const Set primitive = negated ? -s : s;
        if (primitive.isConstant()) {
            const double v = primitive.node()->value();
            if (v < 0) return std::make_shared<DisjunctiveForm>(DisjunctiveForm{Product{}});
            if (v > 0) return std::make_shared<DisjunctiveForm>();
        }
        return std::make_shared<DisjunctiveForm>(DisjunctiveForm{Product{primitive}});
    }

    void check(std::size_t count) const {
        if (count > max_)
            throw std::length_error(
                "disjunctiveForm: more than " + std::to_string(max_) +
                " products (an intersection of unions multiplies out, thesis §6.7); simplify "
                "the set or raise the limit");
    }

    static bool hasSolidProduct(const DisjunctiveForm& f) {
        return std::any_of(f.begin(), f.end(), [](const Product& p) { return p.empty(); });
    }

    FormPtr unite(const DisjunctiveForm& a, const DisjunctiveForm& b) const {
        // A union with an empty product (SOLID everywhere) is SOLID everywhere.
        if (hasSolidProduct(a) || hasSolidProduct(b))
            return std::make_shared<DisjunctiveForm>(DisjunctiveForm{Product{}});
        auto result = std::make_shared<DisjunctiveForm>();
        std::set<std::vector<const Node*>> seen;
        for (const DisjunctiveForm* f : {&a, &b})
            for (const Product& p : *f)
                if (seen.insert(key(p)).second) result->push_back(p);
        check(result->size());
        return result;
    }

    FormPtr intersect(const DisjunctiveForm& a, const DisjunctiveForm& b) const {
        if (!a.empty() && b.size() > max_ / a.size()) check(max_ + 1);
        auto result = std::make_shared<DisjunctiveForm>();
        std::set<std::vector<const Node*>> seen;
        for (const Product& pa : a)
            for (const Product& pb : b) {
                Product p = pa;
                for (const Set& s : pb)
                    if (std::find(p.begin(), p.end(), s) == p.end()) p.push_back(s);
                if (seen.insert(key(p)).second) result->push_back(std::move(p));
            }
        return result;
    }

    std::size_t max_;
    std::unordered_map<std::pair<const Node*, bool>, FormPtr, PairHash> memo_;
};

} // namespace

DisjunctiveForm disjunctiveForm(const Set& set, std::size_t maxProducts) {
    Builder builder(maxProducts);
    return *builder.run(set, false);
}

Set fromDisjunctive(const DisjunctiveForm& form) {
    std::vector<Set> products;
    products.reserve(form.size());
    for (const Product& p : form)
        products.push_back(Set::intersect(p));
    return Set::unite(products);
}

} // namespace orienteer::kernel
