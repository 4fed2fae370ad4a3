#pragma once
// Named dimensions (thesis §3.4.2). svLis-m had a fixed limit of 32; here dimensions are created
// on demand with no limit. A Dimension is a small dense index into a process-wide registry, so
// Points and Boxes can store coordinates in flat arrays. Thread-safe.
//
// Registered names are never released: a Dimension is a plain index that Points, Boxes, tapes
// (their input rows), cell trees and the UI's rasters copy freely, holding no reference, so an
// index given to a new name while an old copy survived would silently read the wrong coordinate
// (and counting every copy would put an atomic on the evaluators' hot paths). The registry is
// bounded instead by reuse: a name registered again gets its first index, and DOF dimensions are
// named "<body>.<dof>" (docs/scene-format.md), so reopening scenes, or another scene with the
// same body and DOF names, adds nothing. It grows by the distinct names a process meets, about a
// hundred bytes each; only fresh() makes a new one on every call.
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

/// Dimensions registered in this process (Dimension::count(); for tests of a long-running
/// process).
std::uint32_t dimensionCount();

} // namespace orienteer::kernel

template <> struct std::hash<orienteer::kernel::Dimension> {
    std::size_t operator()(orienteer::kernel::Dimension d) const noexcept { return d.index(); }
};
