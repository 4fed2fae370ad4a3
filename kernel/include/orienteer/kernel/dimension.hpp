#pragma once
// Named dimensions (thesis §3.4.2). svLis-m had a fixed limit of 32; here dimensions are created
// on demand with no limit. A Dimension is a small dense index into a process-wide registry, so
// Points and Boxes can store coordinates in flat arrays. Thread-safe.
#include <cstdint>
#include <string>
#include <string_view>

namespace orienteer::kernel {

class Dimension {
public:
    /// The dimension called `name`, created on first use. Same name → same Dimension.
    static Dimension named(std::string_view name);
    /// A fresh dimension whose name starts with `prefix` and is unique in this process.
    static Dimension fresh(std::string_view prefix);
    /// Number of dimensions created so far (indices are 0 .. count()-1).
    static std::uint32_t count();

    std::string name() const;
    std::uint32_t index() const { return index_; }

    friend bool operator==(Dimension a, Dimension b) { return a.index_ == b.index_; }
    friend auto operator<=>(Dimension a, Dimension b) { return a.index_ <=> b.index_; }

    /// For deserialisation and dense tables only; `index` must come from index().
    static Dimension fromIndex(std::uint32_t index);

private:
    explicit Dimension(std::uint32_t index) : index_(index) {}
    std::uint32_t index_;
};

} // namespace orienteer::kernel

template <> struct std::hash<orienteer::kernel::Dimension> {
    std::size_t operator()(orienteer::kernel::Dimension d) const noexcept { return d.index(); }
};
