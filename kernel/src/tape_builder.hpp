#pragma once
// How tapes are assembled (internal): Tape::compile (tape.cpp) and pruning (prune.cpp) push
// clauses with operands by clause index; finish() drops clauses the root does not reach, then
// allocates the scratch slots (a slot is reused after its clause's last use) and the sign-only
// flags (tape.hpp).
#include "orienteer/kernel/tape.hpp"

#include <bit>
#include <cstdint>
#include <limits>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace orienteer::kernel {

struct Tape::Data {
    std::vector<Clause> clauses;
    std::vector<Term> terms;
    std::vector<Dimension> inputs;
    std::vector<std::uint8_t> signOnly;
    std::uint32_t slotCount = 0;
};

namespace detail {
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
} // namespace detail

struct TapeBuilder {
    std::vector<Tape::Clause> clauses;
    std::vector<Tape::Term> terms;
    std::vector<Dimension> inputs;
    std::unordered_map<std::uint32_t, std::uint32_t> rowOf;         // dimension index → row
    std::vector<std::pair<std::uint64_t, std::uint32_t>> constants; // value bits → clause
    static constexpr std::size_t kLinearConstants = 64;
    std::unordered_map<std::uint64_t, std::uint32_t> constantIndex; // once constants outgrow it
    std::vector<std::uint32_t> rowFrom; // pruning: old tape's row → row here (kNone: not yet)

    std::uint32_t row(Dimension d) {
        auto [it, inserted] = rowOf.emplace(d.index(), static_cast<std::uint32_t>(inputs.size()));
        if (inserted) inputs.push_back(d);
        return it->second;
    }
    std::uint32_t push(const Tape::Clause& c) {
        clauses.push_back(c);
        return static_cast<std::uint32_t>(clauses.size() - 1);
    }
    std::uint32_t constant(double v) {
        // Pruned tapes hold few distinct constants, and a linear search beats hashing there;
        // a whole map's set (millions of nodes) holds many, and the search would be quadratic.
        const auto bits = std::bit_cast<std::uint64_t>(v);
        if (constants.size() < kLinearConstants) {
            for (const auto& [b, k] : constants)
                if (b == bits) return k;
        } else {
            if (constantIndex.empty())
                for (const auto& [b, k] : constants)
                    constantIndex.emplace(b, k);
            if (auto it = constantIndex.find(bits); it != constantIndex.end()) return it->second;
        }
        Tape::Clause c{};
        c.op = Op::Constant;
        c.imm = v;
        std::uint32_t k = push(c);
        constants.emplace_back(bits, k);
        if (!constantIndex.empty()) constantIndex.emplace(bits, k);
        return k;
    }
    std::uint32_t rowFromOld(std::uint32_t oldRow, std::span<const Dimension> oldInputs) {
        if (rowFrom.empty()) rowFrom.assign(oldInputs.size(), detail::kNone);
        if (rowFrom[oldRow] == detail::kNone) {
            rowFrom[oldRow] = static_cast<std::uint32_t>(inputs.size());
            inputs.push_back(oldInputs[oldRow]);
        }
        return rowFrom[oldRow];
    }
    bool isConst(std::uint32_t k) const { return clauses[k].op == Op::Constant; }

    /// Drops clauses the root (last clause) does not reach and renumbers operands.
    void compact();
    /// The tape of the clauses pushed; the root is the last clause (the constant 0 if none).
    Tape finish();
};

} // namespace orienteer::kernel
