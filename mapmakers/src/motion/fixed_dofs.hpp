#pragma once
// Planning in a slice of C-space (docs/cspace.md "cspace plan"): the design parameters of a map
// (docs/scene-format.md "Design parameters") are coordinates like DOFs, but a plan keeps each at
// the start's value unless PlanOptions::free names it. The planners then search the slice
// through the start: a cell tree cut to the cells holding the fixed values (a lower-dimensional
// cell tree over the other DOFs), traced by the map itself with the fixed values put back.
// Private to motion/.
#include "orienteer/mapmakers/motion/plan.hpp"

#include <optional>
#include <span>
#include <vector>

namespace orienteer::mapmakers::detail {

/// Per DOF of a map: the value the search keeps it at, or nothing (the DOF is searched).
struct FixedDofs {
    std::vector<std::optional<double>> at;

    bool any() const;
    /// The searched DOFs' values of a full configuration.
    std::vector<double> searched(std::span<const double> q) const;
    /// The full configuration of the searched DOFs' values.
    std::vector<double> full(std::span<const double> searched) const;
    std::vector<Dof> searchedDofs(const std::vector<Dof>& dofs) const;
    /// Puts the fixed values back into a result found in the slice.
    void expand(PlanResult& r) const;
};

/// The design parameters of `dofs` not in options.free, at from's values. Throws PlanInputError
/// (goal) when `to` differs from `from` in one, std::invalid_argument when options.free names
/// no parameter of the map.
FixedDofs fixedParameters(const std::vector<Dof>& dofs, const std::vector<double>& from,
                          const std::vector<double>& to, const PlanOptions& options);

/// The cells of `tree` holding the fixed values, over the searched DOFs. A fixed value on a
/// split plane takes the upper cell (cells are closed and conservative on their boundary, as
/// CellTree::classify does).
CellTree sliceCellTree(const CellTree& tree, const FixedDofs& fixed);

/// `map` seen over the searched DOFs only: every query has the fixed values put back.
class FixedDofsMap : public CSpaceMap {
  public:
    FixedDofsMap(const CSpaceMap& map, const FixedDofs& fixed) : map_(map), fixed_(fixed) {}
    std::string method() const override { return map_.method(); }
    std::size_t dofCount() const override;
    bool conservative() const override { return map_.conservative(); }
    ContactMeaning contactMeaning() const override { return map_.contactMeaning(); }
    Classification classify(std::span<const double> q) const override;
    TraceResult trace(std::span<const double> from, std::span<const double> to) const override;
    TraceResult traceProhibited(std::span<const double> from,
                                std::span<const double> to) const override;
    MapStats stats() const override { return map_.stats(); }

  private:
    const CSpaceMap& map_;
    const FixedDofs& fixed_;
};

} // namespace orienteer::mapmakers::detail
