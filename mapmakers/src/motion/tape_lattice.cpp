#include "tape_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace orienteer::mapmakers::detail {

namespace {
/// What the kept cells may hold in all (clauses) before they are dropped and made again as
/// needed: some tens of megabytes per thread at most.
constexpr std::size_t kKeptClauses = std::size_t(1) << 20;
constexpr std::size_t kKeptCells = 16384;
constexpr int kLevelShift = 56;
constexpr std::uint64_t kIndexMask = (std::uint64_t(1) << kLevelShift) - 1;

int levelOf(std::uint64_t x) {
    return int(x >> kLevelShift);
}
/// The last part of a level: 2^(L+1) − 1 half-widths from the root's start, 2 wide.
std::uint64_t lastPart(int level) {
    return (std::uint64_t(1) << (level + 1)) - 2;
}
} // namespace

TapeLattice::TapeLattice(kernel::Tape full, std::vector<kernel::Dimension> dims,
                         std::vector<kernel::Interval> ranges)
    : full_(std::move(full)), dims_(std::move(dims)) {
    for (const kernel::Interval& r : ranges) {
        const double w = r.hi() > r.lo() ? r.hi() - r.lo() : 1.0;
        rootLo_.push_back(r.lo() - 0.5 * w);
        rootWidth_.push_back(2 * w);
    }
}

std::size_t TapeLattice::KeyHash::operator()(const Key& k) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::uint64_t x : k)
        h = (h ^ x) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
}

// A part's side, computed the one way for finding and for pruning: h = W·2^−(L+1) is exact and
// rounding is monotone, so a part lies inside the part that holds it at a lower level.
kernel::Interval TapeLattice::side(std::size_t k, int level, std::uint64_t index) const {
    const double h = std::ldexp(rootWidth_[k], -(level + 1));
    return kernel::Interval(rootLo_[k] + h * double(index), rootLo_[k] + h * double(index + 2));
}

void TapeLattice::trim() {
    if (keptClauses_ > kKeptClauses || cells_.size() + asked_.size() > kKeptCells) {
        cells_.clear(), asked_.clear(), lastAsked_.clear();
        keptClauses_ = 0;
    }
}

TapeLattice::Cell TapeLattice::around(const std::vector<kernel::Interval>& box) {
    const Cell none{&full_, kernel::Interval::entire(), false};
    key_.resize(dims_.size());
    for (std::size_t k = 0; k < dims_.size(); ++k) {
        const double a = box[k].lo(), b = box[k].hi();
        bool found = false;
        for (int level = kDeepest; level >= 0 && !found; --level) {
            const double h = std::ldexp(rootWidth_[k], -(level + 1));
            const double at = std::floor((a - rootLo_[k]) / h);
            if (!(at >= 0)) break; // before the root (or not a number)
            const auto index =
                std::min(static_cast<std::uint64_t>(std::min(at, 1e18)), lastPart(level));
            const kernel::Interval s = side(k, level, index);
            if (a >= s.lo() && b <= s.hi()) {
                key_[k] = std::uint64_t(level) << kLevelShift | index;
                found = true;
            }
        }
        if (!found) return none;
    }
    const Kept* kept = keptOf(key_, false);
    if (!kept) {
        // Asked again for the box just asked for (a range, then a tape): not a second visit.
        if (key_ == lastAsked_) return none;
        auto [it, first] = asked_.try_emplace(key_, true);
        if (first) {
            lastAsked_ = key_;
            return none;
        }
        asked_.erase(it);
        kept = keptOf(key_, true);
    }
    return kept ? Cell{&kept->tape, kept->range, true} : none;
}

// The cell's kept tape and range; made (its parent first) when `make`, else null if not kept.
// Null for the root: the full tape, whose range is not needed.
const TapeLattice::Kept* TapeLattice::keptOf(const Key& key, bool make) {
    if (const auto it = cells_.find(key); it != cells_.end()) return &it->second;
    int deepest = 0;
    for (std::uint64_t x : key)
        deepest = std::max(deepest, levelOf(x));
    if (deepest == 0 || !make) return nullptr;
    const kernel::Tape* from = &full_;
    int step = 0;
    for (int s : kSteps)
        if (s < deepest) step = s;
    if (step > 0) {
        Key parent(key.size());
        for (std::size_t k = 0; k < key.size(); ++k) {
            const int level = levelOf(key[k]), up = std::min(level, step);
            const std::uint64_t index = (key[k] & kIndexMask) >> (level - up);
            parent[k] = std::uint64_t(up) << kLevelShift | std::min(index, lastPart(up));
        }
        if (const Kept* p = keptOf(parent, true)) from = &p->tape; // a node: kept while added
    }
    for (std::size_t k = 0; k < key.size(); ++k)
        box_.set(dims_[k], side(k, levelOf(key[k]), key[k] & kIndexMask));
    auto [range, tape] = evaluator_.evalAndPrune(*from, box_, kernel::PruneMode::Exact);
    keptClauses_ += tape.size();
    return &cells_.emplace(key, Kept{std::move(tape), range}).first->second;
}

} // namespace orienteer::mapmakers::detail
