// The application over design parameters (docs/scene-format.md "Design parameters", thesis
// §9.7), on a hand scene whose answers are known in closed form: a bar [x, x + w] × [y − 0.5,
// y + 0.5] whose length w is the parameter, beside a wall [2, 3] × [−5, 5]. At |y| < 5.5 the
// bar's interior meets the wall's exactly when x + w > 2 and x < 3, so through (x, 0) the bar is
// safe for w < 2 − x (x < 3) and for every w (x > 3). Moving the Design slider redraws the bar
// at its new length and the indicator follows; the slice over (x, param.w) is the map's answer
// and that threshold; the safe-interval readout is [w_lo, 2 − x], checked against FCL too.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/collision_highlight.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/design_readout.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/workspace_picture.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include "ui/test_scenes.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QSlider>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

const char* kBarText = R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
  "parameters":[{"name":"w","range":[0.5,4],"value":1}],
  "obstacles":[{"name":"wall","shape":{"box":[[2,3],[-5,5]]}}],
  "nomads":[{"name":"bar","shape":{"box":[[0,"w"],[-0.5,0.5]]},"dofs":[
    {"name":"x","type":"translate","axis":"x","range":[-9,9]},
    {"name":"y","type":"translate","axis":"y","range":[-9,9]}],"initial":{"x":-5}}]})";

mm::Scene barScene() {
    return mm::parseScene(kBarText, "bar.json");
}

constexpr std::size_t kW = 2; // param.w's index: after the DOFs x, y

/// The closed form at (x, 0, w): Safe / Prohibited clear of the faces, nullopt within `eps`.
std::optional<mm::Classification> closedForm(double x, double w, double eps = 1e-9) {
    const bool meets = x + w > 2 + eps && x < 3 - eps;
    const bool clear = x + w < 2 - eps || x > 3 + eps;
    if (meets) return mm::Classification::Prohibited;
    if (clear) return mm::Classification::Safe;
    return std::nullopt;
}

struct Window {
    MainWindow window{false};
    explicit Window(bool withMap) {
        window.setScene(barScene());
        if (withMap)
            window.setMap(std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(barScene())),
                          "test");
        window.resize(1100, 700);
        window.show();
        QApplication::processEvents();
    }
    void move(double x, double y, double w) {
        window.requestMove(mm::Configuration{{x, y, w}});
        QApplication::processEvents();
    }
};

/// Columns of row `row` whose pixel has the colour `c` (within a small tolerance).
int countInRow(const QImage& image, int row, const QColor& c) {
    int n = 0;
    for (int col = 0; col < image.width(); ++col) {
        const QColor p = orienteer::test::rgbAt(image, col, row);
        n += std::abs(p.red() - c.red()) <= 6 && std::abs(p.green() - c.green()) <= 6 &&
             std::abs(p.blue() - c.blue()) <= 6;
    }
    return n;
}

} // namespace

TEST(DesignUi, MovingTheDesignSliderRedrawsTheBodyAtThatDesign) {
    Window w(false);
    WorkspaceView* view = w.window.workspaceView();
    ASSERT_NE(w.window.dofPanel()->designGroup(), nullptr);
    // At the file's value w = 1 the bar, at x = -5, spans x in [-5, -4].
    EXPECT_NEAR(view->picture().movingBounds(0).min().x(), -5, 1e-6);
    EXPECT_NEAR(view->picture().movingBounds(0).max().x(), -4, 1e-6);
    const QImage before = view->image();
    // World y = 0 is the image's middle row (the camera frames the workspace box's centre).
    const int row = before.height() / 2;
    const int pixelsBefore = countInRow(before, row, WorkspacePicture::bodyColour(0));

    // A planned path's ghosts (as the Plan panel shows them) outlive the redraw.
    view->setGhosts({mm::Configuration{{-7, 3, 1}}, mm::Configuration{{-7, -3, 1}}});

    // The Design slider to w = 3 (the tick nearest it): w = 0.5 + 3.5 t / ticks.
    const int tick = int(std::lround((3.0 - 0.5) / 3.5 * DofPanel::kSliderTicks));
    w.window.dofPanel()->slider(kW)->setValue(tick);
    QApplication::processEvents();
    EXPECT_EQ(view->ghostCount(), 2u);
    const double len = 0.5 + 3.5 * tick / DofPanel::kSliderTicks;
    ASSERT_NEAR(w.window.model()->configuration()[kW], len, 1e-12);
    ASSERT_EQ(view->design(), std::vector<double>{len});
    // The bar is drawn at its new length, from the same origin; its height stays (VTK keeps
    // points in single precision).
    EXPECT_NEAR(view->picture().movingBounds(0).min().x(), -5, 1e-6);
    EXPECT_NEAR(view->picture().movingBounds(0).max().x(), -5 + len, 1e-6);
    EXPECT_NEAR(view->picture().movingBounds(0).max().y(), 0.5, 1e-6);
    // On screen: the bar's row is `len` times as long (k pixels a unit, ± a pixel each end).
    const double k =
        before.height() / (2 * 1.04 * std::max(10.0, 10.0 * before.height() / before.width()));
    const int pixelsAfter = countInRow(view->image(), row, WorkspacePicture::bodyColour(0));
    EXPECT_NEAR(pixelsBefore, k * 1, 2);
    EXPECT_NEAR(pixelsAfter, k * len, 2);
}

TEST(DesignUi, TheIndicatorAndTheOutlinesFollowTheDesign) {
    Window w(false); // the direct test poses the concrete design (no map)
    w.move(0, 0, 1); // x + w = 1 < 2: clear of the wall
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Safe);
    EXPECT_TRUE(w.window.workspaceView()->highlight().highlighted().empty());
    // Only the design changes: the bar, now 3 long, reaches into the wall.
    const int tick = int(std::lround((3.0 - 0.5) / 3.5 * DofPanel::kSliderTicks));
    w.window.dofPanel()->slider(kW)->setValue(tick);
    QApplication::processEvents();
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Prohibited);
    const auto& lit = w.window.workspaceView()->highlight().highlighted();
    EXPECT_NE(std::find(lit.begin(), lit.end(), "bar"), lit.end());
    EXPECT_NE(std::find(lit.begin(), lit.end(), "wall"), lit.end());
    // Exactly 2 long, it touches the wall's face x = 2.
    w.window.dofPanel()->spinBox(kW)->setValue(2.0);
    QApplication::processEvents();
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Contact);
}

TEST(DesignUi, ASliceOverTheParameterIsTheMapsAnswerAndTheClosedFormThreshold) {
    const mm::Scene scene = barScene();
    ConfigurationModel model(scene);
    const auto map = std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene));
    model.setMap(map);
    CSpaceSliceView view(&model);
    view.resize(200, 160);
    view.setAxes(0, kW); // across bar.x, up param.w
    view.show();
    QApplication::processEvents();
    ASSERT_EQ(view.samplesU(), 200u);
    ASSERT_EQ(view.samplesV(), 160u);
    int prohibited = 0, safe = 0;
    for (std::size_t j = 0; j < view.samplesV(); ++j)
        for (std::size_t i = 0; i < view.samplesU(); ++i) {
            const double x = -9 + (i + 0.5) * 18 / view.samplesU();
            const double len = 0.5 + (j + 0.5) * 3.5 / view.samplesV();
            const mm::Classification c = view.sample(i, j);
            ASSERT_EQ(c, map->classify(std::vector<double>{x, 0, len})) << x << " " << len;
            if (const auto expected = closedForm(x, len)) {
                ASSERT_EQ(c, *expected) << x << " " << len;
                prohibited += c == mm::Classification::Prohibited;
                safe += c == mm::Classification::Safe;
            }
        }
    // The band 2 - w < x < 3 is 1 + w wide at w: its area over w in [0.5, 4] is 11.375 of the
    // slice's 18 x 3.5, so that share of the samples (within the samples the faces cross).
    const double samples = double(view.samplesU() * view.samplesV());
    EXPECT_NEAR(prohibited, samples * 11.375 / 63, 2 * (200 + 160));
    EXPECT_NEAR(safe, samples * (1 - 11.375 / 63), 2 * (200 + 160));
    // The image shows it: (2.5, 3) inside the band, (-4, 3) clear of it, and (0.5, 1) clear
    // (x + w = 1.5 < 2).
    const QPoint in = view.pixelOf(2.5, 3), out = view.pixelOf(-4, 3), low = view.pixelOf(0.5, 1);
    EXPECT_EQ(orienteer::test::rgbAt(view.image(), in.x() + 2, in.y() + 2),
              CSpaceSliceView::colour(mm::Classification::Prohibited));
    EXPECT_EQ(orienteer::test::rgbAt(view.image(), out.x() + 2, out.y() + 2),
              CSpaceSliceView::colour(mm::Classification::Safe));
    EXPECT_EQ(orienteer::test::rgbAt(view.image(), low.x() + 2, low.y() + 2),
              CSpaceSliceView::colour(mm::Classification::Safe));
}

TEST(DesignUi, TheReadoutIsTheClosedFormSafeInterval) {
    Window w(true);
    DesignReadout* readout = w.window.designReadout();
    ASSERT_NE(readout, nullptr);
    ASSERT_TRUE(readout->hasInterval());
    EXPECT_EQ(readout->label(0)->objectName(), "param.w.safe");
    // The readout sits in the Design group.
    EXPECT_TRUE(w.window.dofPanel()->designGroup()->isAncestorOf(readout));
    const mm::InterferenceChecker truth(w.window.model()->scene());
    struct Case {
        double x, w, hi;
        bool hiIsRangeEnd;
    };
    for (const Case& c : {Case{0, 1, 2, false}, Case{-1, 1, 3, false}, Case{1.2, 0.5, 0.8, false},
                          Case{-3, 2, 4, true}, Case{4, 1, 4, true}}) {
        w.move(c.x, 0, c.w);
        const SafeInterval& s = readout->interval(0);
        EXPECT_EQ(s.here, mm::Classification::Safe) << c.x;
        EXPECT_NEAR(s.lo, 0.5, 1e-9) << c.x; // nothing stops a shorter bar
        EXPECT_TRUE(s.loIsRangeEnd) << c.x;
        EXPECT_NEAR(s.hi, c.hi, 1e-6) << c.x;
        EXPECT_EQ(s.hiIsRangeEnd, c.hiIsRangeEnd) << c.x;
        if (!c.hiIsRangeEnd) {
            // FCL on the concrete designs either side of the end.
            EXPECT_EQ(truth.classify(mm::Configuration{{c.x, 0, s.hi - 1e-3}}),
                      mm::Classification::Safe);
            EXPECT_EQ(truth.classify(mm::Configuration{{c.x, 0, s.hi + 1e-3}}),
                      mm::Classification::Prohibited);
        }
    }
    w.move(0, 0, 1);
    EXPECT_EQ(readout->label(0)->text(), "safe for w in [0.5, 2]");
    // 1.7 + 1 > 2: inside the wall at this design.
    w.move(1.7, 0, 1);
    EXPECT_EQ(readout->interval(0).here, mm::Classification::Prohibited);
    EXPECT_EQ(readout->label(0)->text(), "not safe here (prohibited)");
}

TEST(DesignUi, WithoutAMapTheReadoutSaysAMapIsNeeded) {
    Window w(false);
    ASSERT_NE(w.window.designReadout(), nullptr);
    EXPECT_FALSE(w.window.designReadout()->hasInterval());
    EXPECT_TRUE(w.window.designReadout()->label(0)->text().contains("needs a map"));
    // A scene without parameters has no Design group and no readout.
    w.window.openScene(QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
    EXPECT_EQ(w.window.designReadout(), nullptr);
    EXPECT_EQ(w.window.dofPanel()->designGroup(), nullptr);
}

TEST(DesignUi, SnapFitReadoutEndsAgreeWithFclOnTheConcreteDesigns) {
    const mm::Scene scene =
        mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/snap_fit_2d.json");
    ConfigurationModel model(scene);
    model.setMap(std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene)));
    DesignReadout readout(&model);
    const mm::InterferenceChecker truth(scene);
    const std::size_t depth = scene.firstParameter();
    int ends = 0;
    // Along the channel at y = 0.15 (the hook under the roof), theta = 0, depth 1.
    for (double x : {-6.0, -3.0, -1.5, 0.0, 1.0, 3.0}) {
        model.requestMove(mm::Configuration{{x, 0.15, 0, 1.0}});
        const SafeInterval& s = readout.interval(0);
        if (s.here != mm::Classification::Safe) continue;
        for (const auto& [end, isRangeEnd, inward] :
             {std::tuple{s.lo, s.loIsRangeEnd, 1.0}, std::tuple{s.hi, s.hiIsRangeEnd, -1.0}}) {
            mm::Configuration q = model.configuration();
            q[depth] = end + inward * 1e-3;
            EXPECT_EQ(truth.classify(q), mm::Classification::Safe) << x << " " << end;
            if (isRangeEnd) continue;
            ++ends;
            q[depth] = end - inward * 1e-3;
            EXPECT_NE(truth.classify(q), mm::Classification::Safe) << x << " " << end;
        }
    }
    EXPECT_GT(ends, 0); // some pose is stopped by a deeper (or shallower) catch
}

// resources/scenes/README.md: at the channel mouth (x = -1, theta = 0) the catch enters for
// |y| <= 2 - lip (the wedge's corners at y ± 1 against the lips' tips at ±(3 - lip)), so the
// readout through (−1, y, 0, 0.4) is [0.4, 2 − y].
TEST(DesignUi, LipReadoutIsTheMouthsClosedForm) {
    const mm::Scene scene = mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) +
                                          "/resources/scenes/housing_catch_lip_2d.json");
    ConfigurationModel model(scene);
    model.setMap(std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene)));
    DesignReadout readout(&model);
    for (double y : {0.8, 1.0, 1.3, -1.1}) {
        model.requestMove(mm::Configuration{{-1, y, 0, 0.4}});
        const SafeInterval& s = readout.interval(0);
        ASSERT_EQ(s.here, mm::Classification::Safe) << y;
        EXPECT_NEAR(s.lo, 0.4, 1e-9) << y;
        EXPECT_TRUE(s.loIsRangeEnd) << y;
        EXPECT_NEAR(s.hi, 2 - std::abs(y), 1e-6) << y;
        EXPECT_FALSE(s.hiIsRangeEnd) << y;
    }
    // Near the axis every lip lets it in: up to the range's end 1.4.
    model.requestMove(mm::Configuration{{-1, 0.3, 0, 0.4}});
    EXPECT_NEAR(readout.interval(0).hi, 1.4, 1e-9);
    EXPECT_TRUE(readout.interval(0).hiIsRangeEnd);
    EXPECT_EQ(readout.label(0)->text(), "safe for lip in [0.4, 1.4]");
}
