// Live editing in the Orienteer window (thesis §9.7; scene_editor.hpp), driven as a user would:
// a mouse drag in the 2-D workspace view moves the rectangles scene's block onto the slider; the
// analytic map is rebuilt in the background and the indicator and C-space slice turn
// prohibited, as the ground-truth interference test (FCL, truth/) of the edited scene says;
// Ctrl+Z puts the block back and the indicator with it; a saved scene loads back to the same
// shapes; two quick edits end with the map of the second; a typed 3-D placement goes through the
// same undo stack.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/placement_dialog.hpp"
#include "orienteer/ui/scene_editor.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;
using Kind = mm::Classification;

QString scenePath(const char* name) {
    return QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name;
}

/// The ground truth: the FCL interference test of the window's scene as it is now.
Kind truth(const MainWindow& window, const mm::Configuration& q) {
    return mm::InterferenceChecker(window.model()->scene()).classify(q);
}

/// Opens a scene at a size where the whole workspace is seen; with `analytic`, builds its map.
void open(MainWindow& window, const char* scene, bool analytic) {
    window.resize(1100, 700);
    window.show();
    window.activateWindow(); // the Edit menu's shortcuts go to the active window
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
    ASSERT_TRUE(window.tryOpenScene(scenePath(scene))) << window.lastError().toStdString();
    QApplication::processEvents();
    if (!analytic) return;
    QSignalSpy ended(&window, &MainWindow::buildEnded);
    MapBuildRequest request;
    request.method = "analytic";
    ASSERT_TRUE(window.startBuild(request));
    ASSERT_TRUE(ended.wait(120000));
    ASSERT_EQ(ended.takeFirst().at(0).toString(), "finished");
    ASSERT_TRUE(window.editor()->rebuild());
    EXPECT_EQ(window.editor()->rebuild()->method, "analytic");
}

/// Waits for the map of the latest edit (no rebuild pending any more, a map shown).
bool waitForRebuild(MainWindow& window) {
    return QTest::qWaitFor(
        [&] { return !window.editor()->rebuildPending() && window.model()->map() != nullptr; },
        120000);
}

/// The slice view's sample under configuration q (axes x, y).
Kind sliceAt(const MainWindow& window, const mm::Configuration& q) {
    const CSpaceSliceView& slice = *window.sliceView();
    if (slice.samplesU() == 0 || slice.samplesV() == 0) {
        ADD_FAILURE() << "the slice view has not sampled";
        return Kind::Contact;
    }
    const mm::Dof& u = window.model()->scene().dofs[slice.uDof()];
    const mm::Dof& v = window.model()->scene().dofs[slice.vDof()];
    const auto i = static_cast<std::size_t>((q[slice.uDof()] - u.lo) / (u.hi - u.lo) *
                                            static_cast<double>(slice.samplesU()));
    const auto j = static_cast<std::size_t>((q[slice.vDof()] - v.lo) / (v.hi - v.lo) *
                                            static_cast<double>(slice.samplesV()));
    return slice.sample(i, j);
}

/// A left-button drag in the workspace view from world point a to world point b.
Eigen::Vector3d drag(WorkspaceView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const QPoint from = view.pixelAt(a).toPoint(), to = view.pixelAt(b).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 8; ++s)
        QTest::mouseMove(&view, from + (to - from) * s / 8);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
    return view.worldAt(to) - view.worldAt(from); // the world move the pixels stand for
}

TEST(SceneEditor, DragMovesTheObstacleTheMapFollowsAndUndoPutsItBack) {
    MainWindow window(false);
    open(window, "rectangles.json", true);
    SceneEditor& editor = *window.editor();
    window.editModeAction()->setChecked(true);
    ASSERT_TRUE(editor.editMode());
    // The slider at its initial x = −5, y = 0, θ = 0: the 2 × 1 rectangle [−6, −4] × [−0.5, 0.5];
    // the block is [2, 4] × [−1, 1].
    const mm::Configuration q = window.model()->configuration();
    ASSERT_DOUBLE_EQ(q[0], -5);
    ASSERT_EQ(truth(window, q), Kind::Safe);
    ASSERT_EQ(window.indicator()->classification(), Kind::Safe);
    ASSERT_EQ(sliceAt(window, q), Kind::Safe);

    // Drag the block's middle onto the slider: a translation of about (−8, 0).
    const Eigen::Vector3d moved = drag(*window.workspaceView(), {3, 0, 0}, {-5, 0.1, 0});
    ASSERT_NEAR(moved.x(), -8, 0.1);
    EXPECT_EQ(editor.undoStack()->count(), 1); // the whole drag is one step
    const mm::Shape& block = window.model()->scene().obstacles[0].shape;
    ASSERT_EQ(block.kind, mm::Shape::Kind::Box);
    EXPECT_NEAR(block.lo.x(), 2 + moved.x(), 1e-9);
    EXPECT_NEAR(block.hi.y(), 1 + moved.y(), 1e-9);
    // At once, before the map is rebuilt, the indicator asks the direct test of the new scene.
    EXPECT_EQ(truth(window, q), Kind::Prohibited);
    EXPECT_EQ(window.indicator()->classification(), Kind::Prohibited);

    ASSERT_TRUE(waitForRebuild(window));
    EXPECT_EQ(window.model()->map()->method(), "analytic");
    EXPECT_EQ(window.model()->map()->classify(q.values), Kind::Prohibited);
    EXPECT_EQ(window.indicator()->classification(), Kind::Prohibited);
    EXPECT_EQ(sliceAt(window, q), Kind::Prohibited);
    EXPECT_GE(editor.lastEditToMapMs(), 0);
    // The map agrees with the ground truth of the edited scene off the slider too.
    for (double x : {-8.0, -3.0, 0.0, 3.0, 6.0}) {
        mm::Configuration p = q;
        p[0] = x;
        const Kind t = truth(window, p);
        if (t != Kind::Contact) {
            EXPECT_EQ(window.model()->map()->classify(p.values), t) << x;
        }
    }

    // Ctrl+Z: the block goes back, the map follows, the indicator is safe again.
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window.model()->scene().obstacles[0].shape.lo.x(), 2);
    EXPECT_EQ(window.model()->scene().obstacles[0].shape.hi.x(), 4);
    ASSERT_TRUE(waitForRebuild(window));
    EXPECT_EQ(window.model()->map()->classify(q.values), Kind::Safe);
    EXPECT_EQ(window.indicator()->classification(), Kind::Safe);
    EXPECT_EQ(sliceAt(window, q), Kind::Safe);
    // Ctrl+Shift+Z: and onto the slider again.
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    ASSERT_TRUE(waitForRebuild(window));
    EXPECT_EQ(window.indicator()->classification(), Kind::Prohibited);
}

TEST(SceneEditor, APressOffTheObstaclesStillPans) {
    MainWindow window(false);
    open(window, "rectangles.json", false);
    window.editModeAction()->setChecked(true);
    WorkspaceView& view = *window.workspaceView();
    const Eigen::Vector3d before = view.worldAt(QPointF(100, 100));
    drag(view, {7, 7, 0}, {6, 6, 0}); // empty workspace: the camera moves, the scene does not
    EXPECT_GT((view.worldAt(QPointF(100, 100)) - before).norm(), 0.5);
    EXPECT_EQ(window.editor()->undoStack()->count(), 0);
    EXPECT_EQ(window.model()->scene().obstacles[0].shape.lo.x(), 2);
}

/// Every number of two shapes, compared (the loader's model of a shape tree).
void expectSameShape(const mm::Shape& a, const mm::Shape& b, const std::string& where) {
    ASSERT_EQ(a.kind, b.kind) << where;
    ASSERT_EQ(a.points.size(), b.points.size()) << where;
    for (std::size_t i = 0; i < a.points.size(); ++i)
        EXPECT_LT((a.points[i] - b.points[i]).norm(), 1e-12) << where << " point " << i;
    EXPECT_LT((a.lo - b.lo).norm() + (a.hi - b.hi).norm(), 1e-12) << where;
    EXPECT_LT((a.center - b.center).norm() + std::abs(a.radius - b.radius), 1e-12) << where;
    EXPECT_LT((a.translate - b.translate).norm(), 1e-12) << where;
    ASSERT_EQ(a.rotate.size(), b.rotate.size()) << where;
    for (std::size_t i = 0; i < a.rotate.size(); ++i) {
        EXPECT_EQ(a.rotate[i].axis, b.rotate[i].axis) << where;
        EXPECT_NEAR(a.rotate[i].angle, b.rotate[i].angle, 1e-12) << where;
    }
    ASSERT_EQ(a.children.size(), b.children.size()) << where;
    for (std::size_t i = 0; i < a.children.size(); ++i)
        expectSameShape(a.children[i], b.children[i], where + "/" + std::to_string(i));
}

TEST(SceneEditor, ACornerDragSavesAndLoadsBackToTheSameScene) {
    MainWindow window(false);
    open(window, "touch_latch_2d.json", false);
    window.editModeAction()->setChecked(true);
    // The first hull or polygon corner of any obstacle, dragged by hand.
    const mm::Scene before = window.model()->scene(); // a copy: edits replace the model's
    std::optional<std::pair<std::size_t, mm::ShapeVertex>> corner;
    for (std::size_t i = 0; i < before.obstacles.size() && !corner; ++i) {
        const auto vs = mm::obstacleVertices(before, i);
        if (!vs.empty()) corner = {i, vs.front()};
    }
    ASSERT_TRUE(corner);
    const Eigen::Vector3d start = corner->second.world;
    WorkspaceView& view = *window.workspaceView();
    const Eigen::Vector3d moved = drag(view, start, start + Eigen::Vector3d(0.3, 0.2, 0));
    ASSERT_EQ(window.editor()->undoStack()->count(), 1) << window.lastError().toStdString();
    const auto after = mm::obstacleVertices(window.model()->scene(), corner->first);
    // The corner is where the pointer took it (the press grabbed it within a few pixels).
    const Eigen::Vector3d expected = start + moved;
    EXPECT_LT((after.front().world - expected).norm(), 1e-9);
    // The pressed obstacle's corners are drawn as white handles in edit mode, and only then.
    const QPoint handle = view.pixelAt(after.back().world).toPoint();
    EXPECT_EQ(view.image().pixelColor(handle), QColor(255, 255, 255));
    window.editModeAction()->setChecked(false);
    EXPECT_NE(view.image().pixelColor(handle), QColor(255, 255, 255));
    window.editModeAction()->setChecked(true);
    // The other corners stay.
    const auto old = mm::obstacleVertices(before, corner->first);
    for (std::size_t k = 1; k < old.size(); ++k)
        EXPECT_LT((after[k].world - old[k].world).norm(), 1e-12) << k;

    QTemporaryDir dir;
    const QString saved = dir.filePath("edited.json");
    ASSERT_TRUE(window.trySaveScene(saved)) << window.lastError().toStdString();
    const mm::Scene reloaded = mm::loadScene(saved.toStdString());
    const mm::Scene& shown = window.model()->scene();
    EXPECT_EQ(reloaded.contentHash, shown.contentHash);
    ASSERT_EQ(reloaded.obstacles.size(), shown.obstacles.size());
    for (std::size_t i = 0; i < shown.obstacles.size(); ++i) {
        EXPECT_EQ(reloaded.obstacles[i].name, shown.obstacles[i].name);
        expectSameShape(reloaded.obstacles[i].shape, shown.obstacles[i].shape,
                        shown.obstacles[i].name);
    }
    // Written through a staging file renamed over it: nothing else is left in the folder.
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{"edited.json"});
}

TEST(SceneEditor, TwoQuickEditsEndWithTheMapOfTheSecond) {
    MainWindow window(false);
    open(window, "rectangles.json", true);
    SceneEditor& editor = *window.editor();
    const mm::Configuration q = window.model()->configuration();
    // First onto the slider (prohibited at q), then, while that map is due or building, on past
    // it (safe at q again): a map of the first edit would say prohibited.
    ASSERT_TRUE(editor.translateObstacle(0, {-8, 0, 0}));
    QTest::qWait(SceneEditor::kDebounceMs + 2);
    ASSERT_TRUE(editor.translateObstacle(0, {-4, 0, 0}));
    EXPECT_EQ(window.model()->scene().obstacles[0].shape.lo.x(), -10);
    ASSERT_TRUE(waitForRebuild(window));
    QTest::qWait(3 * SceneEditor::kDebounceMs); // nothing stale arrives later
    EXPECT_EQ(truth(window, q), Kind::Safe);
    EXPECT_EQ(window.model()->map()->classify(q.values), Kind::Safe);
    mm::Configuration under = q;
    under[0] = -9; // the block is now [−10, −8] × [−1, 1]
    EXPECT_EQ(truth(window, under), Kind::Prohibited);
    EXPECT_EQ(window.model()->map()->classify(under.values), Kind::Prohibited);
    EXPECT_EQ(window.indicator()->classification(), Kind::Safe);
    EXPECT_EQ(editor.undoStack()->count(), 2);
}

TEST(SceneEditor, TypedPlacementOfA3dObstacleIsOneUndoStep) {
    MainWindow window(false);
    open(window, "cuboids.json", false);
    SceneEditor& editor = *window.editor();
    const mm::Scene before = window.model()->scene();
    const mm::Configuration q = window.model()->configuration();
    ASSERT_EQ(truth(window, q), Kind::Safe);
    // The dialog reads the obstacle's placement (none yet) and gives back what is typed.
    PlacementDialog dialog(
        before, [&](std::size_t i) { return mm::obstaclePlacement(editor.json(), 3, i); }, 0);
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(dialog.field(i)->value(), 0);
    // Rotated a quarter turn about z (the world origin), [2, 4] × [−1.5, 1.5] becomes
    // [−1.5, 1.5] × [2, 4]; moved by (−5, −3, 0) it is [−6.5, −3.5] × [−1, 1], over the cuboid
    // at x = −5. Moved without the turn it is [−3, −1] × [−4.5, −1.5], clear of it.
    dialog.field(0)->setValue(-5);
    dialog.field(1)->setValue(-3);
    ASSERT_TRUE(dialog.placement());
    ASSERT_TRUE(editor.placeObstacle(dialog.obstacle(), *dialog.placement()));
    EXPECT_EQ(truth(window, q), Kind::Safe);
    EXPECT_EQ(window.indicator()->classification(), Kind::Safe);
    dialog.field(5)->setValue(90);
    ASSERT_TRUE(editor.placeObstacle(dialog.obstacle(), *dialog.placement()));
    const mm::Shape& placed = window.model()->scene().obstacles[0].shape;
    ASSERT_EQ(placed.kind, mm::Shape::Kind::Transform);
    EXPECT_TRUE(placed.translate.isApprox(Eigen::Vector3d(-5, -3, 0)));
    ASSERT_EQ(placed.rotate.size(), 1u);
    EXPECT_EQ(placed.rotate[0].axis, mm::Axis::Z);
    EXPECT_NEAR(placed.rotate[0].angle, std::numbers::pi / 2, 1e-12);
    EXPECT_EQ(truth(window, q), Kind::Prohibited);
    EXPECT_EQ(window.indicator()->classification(), Kind::Prohibited);
    // The dialog opened again shows what was typed.
    const auto read = mm::obstaclePlacement(editor.json(), 3, 0);
    ASSERT_TRUE(read);
    EXPECT_LT((read->translate - Eigen::Vector3d(-5, -3, 0)).norm(), 1e-12);
    EXPECT_LT((read->angles - Eigen::Vector3d(0, 0, std::numbers::pi / 2)).norm(), 1e-12);
    // Two steps back: the box as the file had it.
    EXPECT_EQ(editor.undoStack()->count(), 2);
    window.undoAction()->trigger();
    window.undoAction()->trigger();
    expectSameShape(window.model()->scene().obstacles[0].shape, before.obstacles[0].shape, "block");
    EXPECT_EQ(window.model()->scene().contentHash, before.contentHash);
    EXPECT_EQ(window.indicator()->classification(), Kind::Safe);
}

} // namespace
