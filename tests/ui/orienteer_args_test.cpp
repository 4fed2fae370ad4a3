// The `orienteer` command line (docs/cspace.md "orienteer"): what is accepted and what is refused,
// and why.
#include "orienteer/ui/orienteer_args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using orienteer::ui::OrienteerArgs;
using orienteer::ui::parseOrienteerArgs;
using orienteer::ui::parseWindowSize;
using orienteer::ui::UsageError;

namespace {
std::string errorOf(const std::vector<std::string>& args) {
    try {
        parseOrienteerArgs(args);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(accepted)";
}
} // namespace

TEST(OrienteerArgs, ScreenshotCommandOfSpec) {
    const OrienteerArgs a = parseOrienteerArgs({"scene.json", "--map", "m.map", "--at", "x=1,y=2",
                                                "--screenshot", "out.png", "--size", "640x480"});
    EXPECT_EQ(a.scene, "scene.json");
    EXPECT_EQ(a.map, "m.map");
    EXPECT_EQ(a.at, "x=1,y=2");
    EXPECT_EQ(a.screenshot, "out.png");
    EXPECT_EQ(a.size, QSize(640, 480));
    EXPECT_TRUE(a.screenshotMode());
    EXPECT_FALSE(a.help);
}

TEST(OrienteerArgs, WindowCommandsAndEqualsForm) {
    EXPECT_FALSE(parseOrienteerArgs({}).scene.has_value());
    const OrienteerArgs a = parseOrienteerArgs({"--size=300x200", "s.json", "--map=m"});
    EXPECT_EQ(a.scene, "s.json");
    EXPECT_EQ(a.map, "m");
    EXPECT_EQ(a.size, QSize(300, 200));
    EXPECT_FALSE(a.screenshotMode());
    EXPECT_TRUE(parseOrienteerArgs({"s.json", "--bogus", "-h"}).help);
}

TEST(OrienteerArgs, SizeMustBeTwoPositiveWholeNumbers) {
    EXPECT_EQ(parseWindowSize("1x1"), QSize(1, 1));
    EXPECT_EQ(parseWindowSize("1280X800"), QSize(1280, 800));
    for (const char* bad : {"", "640", "x480", "640x", "0x480", "640x-1", "64.5x48", "640x480x2",
                            "16385x10", " 640x480", "axb", "99999999999x1"})
        EXPECT_THROW(parseWindowSize(bad), UsageError) << bad;
    const std::string message =
        errorOf({"s.json", "--at", "x=0", "--screenshot", "o.png", "--size", "640"});
    EXPECT_NE(message.find("--size"), std::string::npos) << message;
    EXPECT_NE(message.find("'640'"), std::string::npos) << message;
}

TEST(OrienteerArgs, RefusalsNameTheProblem) {
    EXPECT_NE(errorOf({"s.json", "--frobnicate"}).find("unknown option '--frobnicate'"),
              std::string::npos);
    EXPECT_NE(errorOf({"a.json", "b.json"}).find("unexpected argument 'b.json'"),
              std::string::npos);
    EXPECT_NE(errorOf({"s.json", "--map"}).find("--map needs a value"), std::string::npos);
    EXPECT_NE(errorOf({"s.json", "--map", "a", "--map", "b"}).find("--map given twice"),
              std::string::npos);
    EXPECT_NE(errorOf({"--at", "x=1", "--screenshot", "o.png"}).find("needs a SCENE"),
              std::string::npos);
    EXPECT_NE(errorOf({"s.json", "--screenshot", "o.png"}).find("--screenshot needs --at"),
              std::string::npos);
    EXPECT_NE(errorOf({"s.json", "--at", "x=1", "--screenshot", "o.jpg"}).find("ending in .png"),
              std::string::npos);
    EXPECT_NE(errorOf({"s.json", "--at="}).find("non-empty"), std::string::npos);
}
