// A projection cut into subtrees and assembled (omnimodel/partition.hpp) is the one-process map,
// cell for cell: every method, several split depths, slots built in any order.
#include "orienteer/mapmakers/omnimodel/partition.hpp"

#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <random>

using namespace orienteer::mapmakers;

namespace {

Omnimodel sceneOmnimodel(const char* file) {
    return Omnimodel::fromScene(
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file));
}

/// Builds every slot in `order`, then assembles the map in memory as a map file's reader gets it.
CellTree assembled(PartitionedProjection& p, const std::vector<std::size_t>& order) {
    std::vector<Subtree> built(p.slotCount());
    SubtreeAssembly a(p);
    for (std::size_t i : order) {
        built[i] = p.buildSlot(i);
        a.setSlot(i, built[i].size(), built[i].front().kind);
    }
    EXPECT_TRUE(a.complete());
    std::vector<CellTree::Node> nodes;
    a.emit([&](const CellTree::Node& n) { nodes.push_back(n); },
           [&](std::size_t slot, std::uint64_t base) {
               for (CellTree::Node n : built[slot]) {
                   if (n.kind == CellTree::Kind::Split) n.upper += static_cast<std::uint32_t>(base);
                   nodes.push_back(n);
               }
           });
    EXPECT_EQ(nodes.size(), a.nodeCount());
    return CellTree(p.method(), p.conservative(), p.dofs(), std::move(nodes));
}

struct Scenario {
    const char* scene;
    int depth;
};

class PartitionAllMethods : public ::testing::TestWithParam<Scenario> {};

TEST_P(PartitionAllMethods, AssembledMapIsTheOneProcessMap) {
    const Scenario sc = GetParam();
    const Omnimodel om = sceneOmnimodel(sc.scene);
    for (const std::string& name : projectionMethodNames()) {
        ProjectionOptions o;
        o.method = *projectionMethodFromName(name);
        o.depth = sc.depth;
        o.threads = 1;
        const auto whole = project(om, o);
        const int deepest = PartitionedProjection::maxSplitDepth(resolveResolution(om, o));
        for (int split : {1, 3, deepest / 2, deepest}) {
            PartitionedProjection p(om, o, split);
            std::vector<std::size_t> order(p.slotCount());
            std::iota(order.begin(), order.end(), 0);
            std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(split)));
            const CellTree m = assembled(p, order);
            EXPECT_TRUE(m.sameCells(*whole))
                << sc.scene << " " << name << " split " << split << ": " << m.leafCount()
                << " leaves against " << whole->leafCount();
            // The levels above are counted once, each slot by whoever builds it: the same work.
            if (o.method != ProjectionMethod::IsotropicBSD) {
                EXPECT_EQ(p.boxesExamined(),
                          std::stoull(whole->stats().entries.at("boxes_examined")))
                    << name << " split " << split;
            }
            EXPECT_EQ(p.parameters().entries.at("depth"), whole->stats().entries.at("depth"));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PartitionAllMethods,
                         ::testing::Values(Scenario{"medium_spheres_2d.json", 5},
                                           Scenario{"rectangles.json", 3},
                                           Scenario{"two_link_arm.json", 5}));

TEST(Partition, ThreadsInsideASlotDoNotChangeIt) {
    const Omnimodel om = sceneOmnimodel("rectangles.json");
    ProjectionOptions o;
    o.method = ProjectionMethod::CollDetBSD;
    o.depth = 4;
    o.threads = 4;
    const auto whole = project(om, o);
    PartitionedProjection p(om, o, 2);
    std::vector<std::size_t> order(p.slotCount());
    std::iota(order.rbegin(), order.rend(), 0); // last slot first
    EXPECT_TRUE(assembled(p, order).sameCells(*whole));
}

TEST(Partition, RefusesASplitBelowTheResolution) {
    const Omnimodel om = sceneOmnimodel("medium_spheres_2d.json");
    ProjectionOptions o;
    o.depth = 3; // two DOFs: six halvings
    EXPECT_THROW(PartitionedProjection(om, o, 7), std::invalid_argument);
    EXPECT_THROW(PartitionedProjection(om, o, 0), std::invalid_argument);
    EXPECT_NO_THROW(PartitionedProjection(om, o, 6));
}

TEST(Partition, CancelStopsASlot) {
    const Omnimodel om = sceneOmnimodel("medium_spheres_2d.json");
    std::atomic<bool> cancel{false};
    ProjectionOptions o;
    o.depth = 6;
    o.cancel = &cancel;
    PartitionedProjection p(om, o, 2);
    ASSERT_GT(p.slotCount(), 0u);
    cancel = true;
    EXPECT_THROW(p.buildSlot(0), orienteer::kernel::Cancelled);
}

} // namespace
