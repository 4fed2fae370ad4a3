// The C-space slice view: the slice image agrees with the classification at the sample points
// (direct interference test, or the map), the crosshair follows the configuration, and a click
// moves there through the model — so act solid stops a click beyond a wall at the contact.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"

#include "ui/test_scenes.hpp"

#include <QApplication>
#include <QTest>

#include <gtest/gtest.h>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

mm::Scene rectangles() {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
}

/// Prohibited for a < x < b (DOF 0), contact within 1e-9 of the two faces; exact trace.
class Wall : public mm::CSpaceMap {
  public:
    Wall(double a, double b) : a_(a), b_(b) {}
    std::string method() const override { return "test-wall"; }
    std::size_t dofCount() const override { return 3; }
    bool conservative() const override { return true; }
    mm::ContactMeaning contactMeaning() const override { return mm::ContactMeaning::Surface; }
    mm::Classification classify(std::span<const double> q) const override {
        if (q[0] < a_ - tol_ || q[0] > b_ + tol_) return mm::Classification::Safe;
        return q[0] > a_ + tol_ && q[0] < b_ - tol_ ? mm::Classification::Prohibited
                                                    : mm::Classification::Contact;
    }
    mm::TraceResult trace(std::span<const double> f, std::span<const double> t) const override {
        if (classify(f) != mm::Classification::Safe) return {0, classify(f)};
        const double face = f[0] < a_ ? a_ - tol_ : b_ + tol_;
        const double s = (face - f[0]) / (t[0] - f[0]);
        if (t[0] == f[0] || s < 0 || s > 1) return {1, mm::Classification::Safe};
        return {s, mm::Classification::Contact};
    }
    mm::TraceResult traceProhibited(std::span<const double> f,
                                    std::span<const double> t) const override {
        const double lo = a_ + tol_, hi = b_ - tol_;
        if (f[0] > lo && f[0] < hi) return {0, mm::Classification::Prohibited};
        const double face = f[0] <= lo ? lo : hi;
        const double s = (face - f[0]) / (t[0] - f[0]);
        if (t[0] == f[0] || s < 0 || s > 1) return {1, mm::Classification::Safe};
        return {s, mm::Classification::Contact};
    }
    mm::MapStats stats() const override { return {}; }

  private:
    double a_, b_, tol_ = 1e-9;
};

TEST(CSpaceSliceView, WithoutAMapTheSliceIsTheInterferenceTestAtEverySample) {
    ConfigurationModel model(rectangles());
    CSpaceSliceView view(&model);
    view.resize(128, 128);
    view.show();
    QApplication::processEvents();
    ASSERT_EQ(view.samplesU(), 128u);
    const mm::InterferenceChecker checker(model.scene());
    int prohibited = 0;
    for (std::size_t j = 0; j < view.samplesV(); j += 7)
        for (std::size_t i = 0; i < view.samplesU(); i += 7) {
            mm::Configuration q = model.configuration();
            q[0] = -9 + (i + 0.5) * 18 / 128.0;
            q[1] = -9 + (j + 0.5) * 18 / 128.0;
            EXPECT_EQ(view.sample(i, j), checker.classify(q)) << i << "," << j;
            prohibited += view.sample(i, j) == mm::Classification::Prohibited;
        }
    EXPECT_GT(prohibited, 0);
    // The image shows it: at (3, 0) (inside the block's C-obstacle) red, at (-5, 4) safe.
    const QPoint hit = view.pixelOf(3, 0.6), free = view.pixelOf(-5, 4);
    EXPECT_EQ(orienteer::test::rgbAt(view.image(), hit.x() + 3, hit.y() - 4),
              CSpaceSliceView::colour(mm::Classification::Prohibited));
    EXPECT_EQ(orienteer::test::rgbAt(view.image(), free.x() + 3, free.y() + 3),
              CSpaceSliceView::colour(mm::Classification::Safe));
}

TEST(CSpaceSliceView, TheCrosshairFollowsAndAClickMovesThroughActSolid) {
    ConfigurationModel model(rectangles());
    model.setMap(std::make_shared<Wall>(0.0, 0.1));
    CSpaceSliceView view(&model);
    view.resize(180, 180);
    view.show();
    QApplication::processEvents();
    // The crosshair at the initial (-5, 0) is drawn dark over the slice colours.
    const QPoint c = view.pixelOf(-5, 0);
    EXPECT_LT(orienteer::test::rgbAt(view.image(), c.x() + 12, c.y()).lightness(), 60);

    const QPoint target = view.pixelOf(5, 4);
    QTest::mouseClick(&view, Qt::LeftButton, {}, target);
    double u = 0, v = 0;
    view.valuesAt(target, u, v);
    EXPECT_EQ(model.configuration()[0], u); // act solid off: straight there, past the wall
    EXPECT_EQ(model.configuration()[1], v);

    model.setActSolid(true);
    QTest::mouseClick(&view, Qt::LeftButton, {}, view.pixelOf(-5, 0));
    EXPECT_NEAR(model.configuration()[0], 0.1, 1e-6); // stopped at the wall's far face
    EXPECT_EQ(model.classification(), mm::Classification::Contact);
    const QPoint moved = view.pixelOf(model.configuration()[0], model.configuration()[1]);
    EXPECT_LT(orienteer::test::rgbAt(view.image(), moved.x() + 12, moved.y()).lightness(), 60);
}

} // namespace
