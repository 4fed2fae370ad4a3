// CellTreeMapStream (io/cell_tree_stream.hpp): node by node, the same bytes as writeCellTreeMap,
// and nothing left behind when a stream is abandoned.
#include "orienteer/mapmakers/io/cell_tree_stream.hpp"

#include "orienteer/mapmakers/io/cell_tree_file.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

class CellTreeStream : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("orienteer_stream_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        scene = loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
        ProjectionOptions o;
        o.depth = 3;
        o.threads = 1;
        map = buildOmnimodelMap(scene, "collDetBSD", o);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
    fs::path dir;
    Scene scene;
    std::unique_ptr<CellTree> map;
};

TEST_F(CellTreeStream, WritesWhatWriteCellTreeMapWrites) {
    const fs::path whole = dir / "whole.map", streamed = dir / "streamed.map";
    writeCellTreeMap(whole.string(), scene, *map);
    // Nodes in two pieces: the first alone, the rest as records of a subtree placed at 1.
    CellTreeMapStream s(streamed.string(), scene, map->method(), map->dofs(), map->extraStats(),
                        map->nodes().size());
    s.node(map->nodes().front());
    std::string rest;
    for (std::size_t i = 1; i < map->nodes().size(); ++i) {
        CellTree::Node n = map->nodes()[i];
        if (n.kind == CellTree::Kind::Split) n.upper -= 1; // counted from the subtree's root
        char r[CellTree::kNodeRecordBytes];
        CellTree::putNodeRecord(r, n);
        rest.append(r, sizeof r);
    }
    s.records(rest.data(), map->nodes().size() - 1, 1);
    EXPECT_FALSE(fs::exists(streamed)); // nothing at the target before commit
    s.commit();
    ASSERT_GT(map->nodes().size(), 3u);
    EXPECT_TRUE(slurp(streamed) == slurp(whole)) << "the streamed file differs";
    EXPECT_TRUE(loadMap(streamed.string(), scene.contentHash));
    EXPECT_EQ(entries(), 2u); // no temporary left
}

TEST_F(CellTreeStream, AbandonedStreamLeavesNothing) {
    const fs::path target = dir / "never.map";
    {
        CellTreeMapStream s(target.string(), scene, map->method(), map->dofs(), map->extraStats(),
                            map->nodes().size());
        s.node(map->nodes().front());
    }
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(entries(), 0u);
}

TEST_F(CellTreeStream, RefusesAShortMap) {
    const fs::path target = dir / "short.map";
    CellTreeMapStream s(target.string(), scene, map->method(), map->dofs(), map->extraStats(),
                        map->nodes().size());
    s.node(map->nodes().front());
    EXPECT_THROW(s.commit(), std::logic_error);
    EXPECT_FALSE(fs::exists(target));
}

TEST_F(CellTreeStream, UnwritableDirectoryIsAMapFileError) {
    try {
        CellTreeMapStream s((dir / "no" / "such" / "dir.map").string(), scene, map->method(),
                            map->dofs(), map->extraStats(), 1);
        FAIL() << "expected MapFileError";
    } catch (const MapFileError& e) {
        EXPECT_NE(std::string(e.what()).find("dir.map: cannot create a temporary file"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
