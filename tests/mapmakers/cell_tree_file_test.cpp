// Omnimodel maps through map files: round trip, header agreement, corrupt files refused.
#include "orienteer/mapmakers/io/cell_tree_file.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include "orienteer/kernel/sweep.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace orienteer::mapmakers;
using orienteer::kernel::Box;
using orienteer::kernel::Dimension;
using orienteer::kernel::Interval;
using orienteer::kernel::Set;

namespace {

const Dimension X = Dimension::named("x"), Y = Dimension::named("y");

Scene discScene() {
    Scene s;
    s.name = "discs";
    s.contentHash = "0123456789abcdef";
    for (const char* n : {"x", "y"}) {
        Dof d;
        d.name = n;
        d.fullName = std::string("disc.") + n;
        d.type = DofType::Translate;
        d.axis = n[0] == 'x' ? Axis::X : Axis::Y;
        d.lo = -4;
        d.hi = 4;
        s.dofs.push_back(d);
    }
    return s;
}

std::unique_ptr<CellTree> discMap(ProjectionMethod m) {
    auto disc = [](Set px, Set py, double r) { return sqrt(px * px + py * py) - Set::constant(r); };
    const Dimension qx = Dimension::named("disc.x"), qy = Dimension::named("disc.y");
    Set nomad = orienteer::kernel::sweepTranslate(disc(Set::var(X), Set::var(Y), 1), X, qx);
    nomad = orienteer::kernel::sweepTranslate(nomad, Y, qy);
    Omnimodel om(
        {X, Y}, Box{{X, Interval(-4, 4)}, {Y, Interval(-4, 4)}},
        {{"disc.x", qx, DofType::Translate, -4, 4}, {"disc.y", qy, DofType::Translate, -4, 4}},
        nomad & disc(Set::var(X) - Set::constant(0.5), Set::var(Y), 1.5));
    ProjectionOptions o;
    o.method = m;
    o.depth = 6;
    return project(om, o);
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("orienteer_o_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

} // namespace

TEST(CellTreeFile, RoundTripsEveryMethodWithItsAnswers) {
    const Scene scene = discScene();
    for (const std::string& name : projectionMethodNames()) {
        const auto map = discMap(*projectionMethodFromName(name));
        const std::string path = tempPath(name + ".map");
        writeCellTreeMap(path, scene, *map);
        const MapFileContents c = readMapFile(path, scene.contentHash);
        EXPECT_EQ(c.header.method, name);
        EXPECT_EQ(c.header.parameter("depth"), "6,6");
        const auto back = cellTreeFromContents(c, path);
        EXPECT_TRUE(back->sameCells(*map)) << name;
        EXPECT_EQ(back->conservative(), name != "collDetPoint");
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(-4, 4);
        for (int i = 0; i < 1000; ++i) {
            const double q[2] = {u(rng), u(rng)};
            ASSERT_EQ(back->classify(q), map->classify(q));
        }
        const auto lines = describeCellTree(*back);
        EXPECT_FALSE(lines.empty());
        EXPECT_EQ(lines.front().rfind("leaves: ", 0), 0u) << lines.front();
        std::filesystem::remove(path);
    }
}

TEST(CellTreeFile, CorruptOrMismatchedFilesAreRefusedWithTheFileName) {
    const Scene scene = discScene();
    const auto map = discMap(ProjectionMethod::CollDetBSD);
    const std::string path = tempPath("corrupt.map");
    writeCellTreeMap(path, scene, *map);
    MapFileContents c = readMapFile(path);
    // A payload that passes the file checksum but is not a cell tree.
    c.payload = "not a tree";
    try {
        cellTreeFromContents(c, path);
        FAIL() << "bad payload accepted";
    } catch (const MapFileError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    // Header DOFs that differ from the payload's.
    c = readMapFile(path);
    c.header.dofs[0].hi = 5;
    EXPECT_THROW(cellTreeFromContents(c, path), MapFileError);
    c = readMapFile(path);
    c.header.method = "analytic";
    EXPECT_THROW(cellTreeFromContents(c, path), MapFileError);
    // Truncating the file is caught by the map-file layer.
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size - 7);
    EXPECT_THROW(readMapFile(path), MapFileError);
    std::filesystem::remove(path);
    // A scene whose DOFs are not the map's.
    Scene other = scene;
    other.dofs.pop_back();
    EXPECT_THROW(writeCellTreeMap(path, other, *map), std::invalid_argument);
}
