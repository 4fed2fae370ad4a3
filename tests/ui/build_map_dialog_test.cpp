// File ▸ Build map…: analytic maps ignore depth, workspace depth and threads, so the dialog
// disables those fields for analytic and enables them again for the omnimodel methods; the
// request it returns carries the fields only for methods that use them.
#include "orienteer/ui/build_map_dialog.hpp"

#include <QComboBox>
#include <QSpinBox>

#include <gtest/gtest.h>

namespace {

using namespace orienteer::ui;

bool fieldsEnabled(const BuildMapDialog& d) {
    const bool depth = d.depthBox()->isEnabled();
    EXPECT_EQ(d.workspaceDepthBox()->isEnabled(), depth);
    EXPECT_EQ(d.threadsBox()->isEnabled(), depth);
    return depth;
}

TEST(BuildMapDialog, AnalyticDisablesDepthAndThreadsTheOmnimodelMethodsEnableThem) {
    BuildMapDialog dialog("analytic");
    EXPECT_EQ(dialog.methodBox()->currentText().toStdString(), "analytic");
    EXPECT_FALSE(fieldsEnabled(dialog));
    for (const std::string m :
         {"collDetPoint", "collDetBox", "collDetBSD", "isotropicBSD", "L-collDetBSD"}) {
        ASSERT_TRUE(dialog.setMethod(m)) << m;
        EXPECT_TRUE(fieldsEnabled(dialog)) << m;
        ASSERT_TRUE(dialog.setMethod("analytic"));
        EXPECT_FALSE(fieldsEnabled(dialog)) << "after " << m;
    }
    EXPECT_FALSE(dialog.setMethod("no-such-method"));
}

TEST(BuildMapDialog, TheRequestCarriesDepthAndThreadsOnlyForMethodsThatUseThem) {
    BuildMapDialog dialog("collDetBox");
    EXPECT_TRUE(fieldsEnabled(dialog));
    dialog.depthBox()->setValue(5);
    dialog.workspaceDepthBox()->setValue(6);
    dialog.threadsBox()->setValue(2);
    MapBuildRequest r = dialog.request();
    EXPECT_EQ(r.method, "collDetBox");
    EXPECT_EQ(r.depth, 5);
    EXPECT_EQ(r.workspaceDepth, 6);
    EXPECT_EQ(r.threads, 2u);
    dialog.setMethod("analytic");
    r = dialog.request();
    EXPECT_EQ(r.method, "analytic");
    EXPECT_EQ(r.depth, MapBuildRequest{}.depth);
    EXPECT_EQ(r.workspaceDepth, MapBuildRequest{}.workspaceDepth);
    EXPECT_EQ(r.threads, MapBuildRequest{}.threads);
}

TEST(BuildMapDialog, AnUnknownPreferredMethodLeavesTheFirst) {
    // A scene's mapmaker.method may name nothing the dialog offers.
    BuildMapDialog dialog("ouija");
    EXPECT_EQ(dialog.methodBox()->currentIndex(), 0);
    EXPECT_EQ(dialog.methodBox()->count(), 6);
}

} // namespace
