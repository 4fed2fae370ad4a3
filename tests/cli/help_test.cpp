// `cspace --help` / `orienteer --help` describe the commands of docs/cspace.md; exit statuses
// follow docs/cspace.md "Exit status".
#include "util/run_process.hpp"

#include <gtest/gtest.h>

using orienteer::test::runProgram;

TEST(CspaceHelp, NamesEverySpecCommand) {
    auto r = runProgram("cspace", {"--help"});
    EXPECT_EQ(r.status, 0);
    for (const char* cmd :
         {"cspace map SCENE -o MAP", "cspace classify MAP --at CONFIG", "--batch CONFIGS.csv",
          "cspace trace MAP --from CONFIG --to CONFIG", "cspace validate SCENE MAP",
          "cspace check SCENE --at CONFIG", "cspace info", "--method", "--depth",
          "--workspace-depth", "--threads", "--samples", "--seed", "--band"})
        EXPECT_NE(r.out.find(cmd), std::string::npos) << "help lacks: " << cmd;
}

TEST(CspaceHelp, ValidateHelpSaysWhatEachCountMeans) {
    auto r = runProgram("cspace", {"validate", "--help"});
    EXPECT_EQ(r.status, 0) << r.err;
    for (const char* s : {"--band B", "agree", "within band", "wrong safe", "wrong prohibited",
                          "spurious contact", "contact answers", "precise map", "approximate map",
                          "result: INVALID", "Exit status 1", "collDetPoint"})
        EXPECT_NE(r.out.find(s), std::string::npos) << "validate --help lacks: " << s;
}

TEST(CspaceHelp, UnknownCommandIsBadInput) {
    auto r = runProgram("cspace", {"frobnicate"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(CspaceHelp, NoArgumentsPrintsUsageAndFails) {
    auto r = runProgram("cspace", {});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("Usage:"), std::string::npos);
}

#ifdef ORIENTEER_HAVE_GUI
TEST(OrienteerHelp, NamesScreenshotMode) {
    auto r = runProgram("orienteer", {"--help"}, {"QT_QPA_PLATFORM=offscreen"});
    EXPECT_EQ(r.status, 0);
    for (const char* s :
         {"orienteer [SCENE [--map MAP] [--at CONFIG]]", "--at CONFIG", "--screenshot OUT.png",
          "--size WxH", "classification: <word>", "OMPL.app problem (.cfg)"})
        EXPECT_NE(r.out.find(s), std::string::npos) << "help lacks: " << s;
}
#endif
