// Periodic rotate DOFs (docs/scene-format.md "Periodic DOFs"): values wrap modulo 2π in every
// map kind's classify, segments go the short way round the seam (traceShortWay), and map files
// record the flag — old files without it take the scene files' default rule. Answers are
// checked against the independent ground truth (InterferenceChecker).
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "util/periodic_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace mm = orienteer::mapmakers;
using mm::Classification;
using orienteer::test::periodicBarScene;

constexpr double kPi = std::numbers::pi;

mm::Dof rotateDof(double lo, double hi, bool periodic) {
    mm::Dof d;
    d.name = d.fullName = "r";
    d.type = mm::DofType::Rotate;
    d.axis = mm::Axis::Z;
    d.lo = lo;
    d.hi = hi;
    d.periodic = periodic;
    return d;
}

mm::Dof translateDof(double lo, double hi) {
    mm::Dof d;
    d.name = d.fullName = "x";
    d.lo = lo;
    d.hi = hi;
    return d;
}

std::filesystem::path tempDir() {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("orienteer_periodic_" + std::to_string(::getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    return dir;
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The ground truth's first non-safe point of the short-way segment: the checker at fine steps,
/// then bisection between the last safe and the first non-safe sample.
double truthFirstHit(const mm::InterferenceChecker& checker, const mm::Scene& scene,
                     const std::vector<double>& from, const std::vector<double>& to) {
    auto safeAt = [&](double t) {
        return checker.classify(mm::Configuration{mm::shortWayPoint(scene.dofs, from, to, t)}) ==
               Classification::Safe;
    };
    const int steps = 4000;
    double lo = 0, hi = 1;
    bool found = false;
    for (int i = 1; i <= steps && !found; ++i)
        if (!safeAt(static_cast<double>(i) / steps)) {
            lo = static_cast<double>(i - 1) / steps;
            hi = static_cast<double>(i) / steps;
            found = true;
        }
    if (!found) return 1.0;
    for (int i = 0; i < 50; ++i)
        (safeAt(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    return hi;
}

TEST(Periodic, WrapTurnTakesValuesModuloAFullTurnIntoTheRange) {
    EXPECT_EQ(mm::wrapTurn(1.0, -kPi, kPi), 1.0); // in range: untouched
    EXPECT_EQ(mm::wrapTurn(kPi, -kPi, kPi), kPi); // both ends of the seam are in range
    EXPECT_EQ(mm::wrapTurn(-kPi, -kPi, kPi), -kPi);
    EXPECT_NEAR(mm::wrapTurn(4.0, -kPi, kPi), 4.0 - 2 * kPi, 1e-15);
    EXPECT_NEAR(mm::wrapTurn(-4.0, -kPi, kPi), -4.0 + 2 * kPi, 1e-15);
    EXPECT_NEAR(mm::wrapTurn(1.0 + 6 * kPi, -kPi, kPi), 1.0, 1e-14);
    EXPECT_NEAR(mm::wrapTurn(7.0, 0, 2 * kPi), 7.0 - 2 * kPi, 1e-15);
    // A range wider than a turn keeps every value it holds; others land in [lo, lo + 2π).
    EXPECT_EQ(mm::wrapTurn(5.0, -2 * kPi, 2 * kPi), 5.0);
    EXPECT_NEAR(mm::wrapTurn(7.0, -2 * kPi, 2 * kPi), 7.0 - 4 * kPi, 1e-14);
    for (double v = -40; v <= 40; v += 0.37) {
        const double w = mm::wrapTurn(v, -kPi, kPi);
        EXPECT_GE(w, -kPi);
        EXPECT_LE(w, kPi);
        EXPECT_NEAR(std::remainder(w - v, 2 * kPi), 0, 1e-12) << v;
    }
    // Only periodic DOFs wrap.
    EXPECT_EQ(mm::wrapValue(rotateDof(-kPi, kPi, false), 4.0), 4.0);
    EXPECT_EQ(mm::wrapValue(translateDof(-1, 1), 4.0), 4.0);
}

TEST(Periodic, TheDefaultRuleIsAFullTurnOfRotation) {
    EXPECT_TRUE(mm::spansFullTurn(mm::DofType::Rotate, -kPi, kPi));
    EXPECT_TRUE(mm::spansFullTurn(mm::DofType::Rotate, 0, 7));
    EXPECT_FALSE(mm::spansFullTurn(mm::DofType::Rotate, -3.14159265, 3.14159265)); // < 2π
    EXPECT_FALSE(mm::spansFullTurn(mm::DofType::Translate, -10, 10));
    EXPECT_TRUE(periodicBarScene().dofs[1].periodic);
    EXPECT_FALSE(periodicBarScene(false).dofs[1].periodic);
    // A program that narrows a periodic DOF's range (a window of the C-space) is left with an
    // interval: nothing wraps it any more.
    mm::Dof narrowed = periodicBarScene().dofs[1];
    EXPECT_TRUE(mm::wraps(narrowed));
    narrowed.lo = -1;
    narrowed.hi = 1;
    EXPECT_FALSE(mm::wraps(narrowed));
    EXPECT_EQ(mm::wrapValue(narrowed, 4.0), 4.0);
    const std::vector<mm::Dof> window{narrowed};
    EXPECT_EQ(mm::splitAtSeams(window, std::vector<double>{0.9}, std::vector<double>{-0.9}).size(),
              1u);
}

TEST(Periodic, ASegmentAcrossTheSeamIsCutThereIntoInRangePieces) {
    const std::vector<mm::Dof> dofs{rotateDof(-kPi, kPi, true)};
    const std::vector<double> a{3.0}, b{-3.0};
    EXPECT_NEAR(mm::shortWayLength(dofs, a, b), 2 * kPi - 6, 1e-14);
    const auto pieces = mm::splitAtSeams(dofs, a, b);
    ASSERT_EQ(pieces.size(), 2u);
    // 3 → π is (π − 3) of the (2π − 6) the segment turns: half of it.
    EXPECT_EQ(pieces[0].t0, 0.0);
    EXPECT_NEAR(pieces[0].t1, 0.5, 1e-14);
    EXPECT_EQ(pieces[0].from[0], 3.0);
    EXPECT_NEAR(pieces[0].to[0], kPi, 1e-14);
    EXPECT_EQ(pieces[1].t0, pieces[0].t1);
    EXPECT_EQ(pieces[1].t1, 1.0);
    EXPECT_NEAR(pieces[1].from[0], -kPi, 1e-14);
    EXPECT_EQ(pieces[1].to[0], -3.0);
    // The points of the segment turn through the seam, not through 0.
    EXPECT_NEAR(mm::shortWayPoint(dofs, a, b, 0.25)[0], 3 + 0.25 * (2 * kPi - 6), 1e-14);
    EXPECT_NEAR(mm::shortWayPoint(dofs, a, b, 0.75)[0], -3 - 0.25 * (2 * kPi - 6), 1e-14);
    EXPECT_EQ(mm::shortWayPoint(dofs, a, b, 1.0)[0], -3.0);

    // Not periodic: the one straight piece through 0, as given.
    const std::vector<mm::Dof> bounded{rotateDof(-kPi, kPi, false)};
    const auto straight = mm::splitAtSeams(bounded, a, b);
    ASSERT_EQ(straight.size(), 1u);
    EXPECT_EQ(straight[0].from, a);
    EXPECT_EQ(straight[0].to, b);
    EXPECT_EQ(mm::shortWayLength(bounded, a, b), 6.0);
    // Periodic but the straight way is the short one: untouched, ends exactly as given.
    const auto same = mm::splitAtSeams(dofs, std::vector<double>{-1.0}, std::vector<double>{2.0});
    ASSERT_EQ(same.size(), 1u);
    EXPECT_EQ(same[0].from[0], -1.0);
    EXPECT_EQ(same[0].to[0], 2.0);
}

TEST(Periodic, TwoSeamsCutASegmentIntoThreePiecesAndOtherDofsRunStraightThrough) {
    const std::vector<mm::Dof> dofs{translateDof(-1, 1), rotateDof(-kPi, kPi, true),
                                    rotateDof(0, 2 * kPi, true)};
    // x: −1 → 1; r1: 3 → −2.9 (crosses π after (π − 3)/(2π − 5.9)); r2: 0.1 → 6.2 (crosses 0
    // going down after 0.1 / (0.1 + 2π − 6.2)).
    const std::vector<double> a{-1, 3.0, 0.1}, b{1, -2.9, 6.2};
    const double turn1 = 2 * kPi - 5.9, turn2 = 0.1 + (2 * kPi - 6.2);
    const double c1 = (kPi - 3.0) / turn1, c2 = 0.1 / turn2;
    ASSERT_LT(c1, c2);
    const auto pieces = mm::splitAtSeams(dofs, a, b);
    ASSERT_EQ(pieces.size(), 3u);
    EXPECT_NEAR(pieces[0].t1, c1, 1e-14);
    EXPECT_NEAR(pieces[1].t1, c2, 1e-14);
    EXPECT_NEAR(pieces[0].to[1], kPi, 1e-14);       // r1 reaches π...
    EXPECT_NEAR(pieces[1].from[1], -kPi, 1e-14);    // ...and goes on from −π
    EXPECT_NEAR(pieces[1].to[2], 0.0, 1e-14);       // r2 reaches its seam from above...
    EXPECT_NEAR(pieces[2].from[2], 2 * kPi, 1e-14); // ...and goes on from its other end
    for (const auto& p : pieces) {
        EXPECT_NEAR(p.from[0], -1 + 2 * p.t0, 1e-14); // x runs straight, on one parameter
        EXPECT_NEAR(p.to[0], -1 + 2 * p.t1, 1e-14);
        for (std::size_t k = 0; k < dofs.size(); ++k) {
            EXPECT_TRUE(dofs[k].contains(p.from[k]) && dofs[k].contains(p.to[k]));
            // Each piece is one straight run of the short-way segment.
            const auto mid = mm::shortWayPoint(dofs, a, b, 0.5 * (p.t0 + p.t1));
            EXPECT_NEAR(0.5 * (p.from[k] + p.to[k]), mid[k], 1e-12) << k;
        }
    }
    EXPECT_EQ(pieces[2].to, b);
}

TEST(Periodic, EndingOnTheSeamFromTheFarSideIsOnePiece) {
    const std::vector<mm::Dof> dofs{rotateDof(-kPi, kPi, true)};
    // 3 → −π is the short way 3 → π: no piece beyond the seam, and no turn back through 0.
    const auto pieces = mm::splitAtSeams(dofs, std::vector<double>{3.0}, std::vector<double>{-kPi});
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].from[0], 3.0);
    EXPECT_EQ(pieces[0].to[0], kPi);
    // Starting on the seam and turning away from it across: the piece starts at the other end.
    const auto away = mm::splitAtSeams(dofs, std::vector<double>{kPi}, std::vector<double>{-3.0});
    ASSERT_EQ(away.size(), 1u);
    EXPECT_EQ(away[0].from[0], -kPi);
    EXPECT_EQ(away[0].to[0], -3.0);
    // Out-of-range ends are wrapped first.
    const auto wrapped = mm::splitAtSeams(dofs, std::vector<double>{3.0 + 2 * kPi},
                                          std::vector<double>{-3.0 - 4 * kPi});
    ASSERT_EQ(wrapped.size(), 2u);
    EXPECT_NEAR(wrapped[0].from[0], 3.0, 1e-14);
    EXPECT_NEAR(wrapped[1].to[0], -3.0, 1e-14);
}

constexpr int kDepth = 7; // collDetBox cells 2π / 128 wide in theta

/// The maps of the bar scene (periodic or not): analytic, and one omnimodel method
/// (collDetBox), built once for the whole suite.
const std::vector<std::shared_ptr<const mm::CSpaceMap>>& barMaps(const mm::Scene& scene) {
    static std::map<bool, std::vector<std::shared_ptr<const mm::CSpaceMap>>> built;
    const bool periodic = scene.dofs.at(1).periodic;
    auto& maps = built[periodic];
    if (maps.empty()) {
        mm::ProjectionOptions o;
        o.depth = kDepth;
        maps = {
            std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene)),
            std::shared_ptr<const mm::CSpaceMap>(mm::buildOmnimodelMap(scene, "collDetBox", o))};
    }
    return maps;
}

TEST(Periodic, EveryMapKindClassifiesAWrappedValueAsTheInRangeOne) {
    const mm::Scene scene = periodicBarScene();
    const mm::InterferenceChecker checker(scene);
    for (const auto& map : barMaps(scene)) {
        SCOPED_TRACE(map->method());
        int agreeWithTruth = 0, samples = 0;
        for (double x = -0.5; x <= 0.5; x += 0.25)
            for (double t = -kPi; t <= kPi; t += 0.05) {
                const Classification c = map->classify(std::vector<double>{x, t});
                for (int turns : {-3, -1, 1, 2, 5})
                    EXPECT_EQ(map->classify(std::vector<double>{x, t + turns * 2 * kPi}), c)
                        << "x=" << x << " theta=" << t << " turns=" << turns;
                std::vector<Classification> batch(2);
                map->classifyBatch(std::vector<double>{x, t + 2 * kPi, x, t - 4 * kPi}, batch);
                EXPECT_EQ(batch[0], c);
                EXPECT_EQ(batch[1], c);
                const Classification truth = checker.classify(mm::Configuration{{x, t}});
                ++samples;
                agreeWithTruth += c == truth;
                // Conservative maps never call a prohibited configuration safe.
                if (truth == Classification::Prohibited) {
                    EXPECT_NE(c, Classification::Safe);
                }
                if (c == Classification::Safe) {
                    EXPECT_EQ(truth, Classification::Safe);
                }
            }
        if (map->method() == "analytic") {
            EXPECT_EQ(agreeWithTruth, samples);
        }
    }
    // The seam itself: the bar points at the seam block, from either end and either turn.
    for (double t : {kPi, -kPi, 3 * kPi, -5 * kPi})
        EXPECT_EQ(checker.classify(mm::Configuration{{0, t}}), Classification::Prohibited);
}

TEST(Periodic, ATraceAcrossTheSeamFindsTheBlockThereAndWithoutPeriodicTheOneAtZero) {
    for (bool periodic : {true, false}) {
        SCOPED_TRACE(periodic ? "periodic" : "periodic: false");
        const mm::Scene scene = periodicBarScene(periodic);
        const mm::InterferenceChecker checker(scene);
        // From 2.9: clear of the seam block by more than a collDetBox cell.
        const std::vector<double> from{0.2, 2.9}, to{0.2, -2.9};
        const double truth = truthFirstHit(checker, scene, from, to);
        ASSERT_LT(truth, 1.0);
        const double theta = mm::shortWayPoint(scene.dofs, from, to, truth)[1];
        if (periodic)
            EXPECT_GT(std::abs(theta), 3.0) << theta; // on the way through ±π
        else
            EXPECT_LT(std::abs(theta), 0.2) << theta; // on the way through 0
        for (const auto& map : barMaps(scene)) {
            SCOPED_TRACE(map->method());
            const mm::TraceResult r = mm::traceShortWay(*map, scene.dofs, from, to);
            ASSERT_NE(r.classification, Classification::Safe);
            const double cell = 2 * kPi / (1 << kDepth) / mm::shortWayLength(scene.dofs, from, to);
            if (map->method() == "analytic") {
                EXPECT_NEAR(r.t, truth, 1e-6);
                const mm::TraceResult p = mm::traceProhibitedShortWay(*map, scene.dofs, from, to);
                EXPECT_NEAR(p.t, truth, 1e-6);
            } else { // conservative: no later than the truth, within a cell of it
                EXPECT_LE(r.t, truth + 1e-9);
                EXPECT_GE(r.t, truth - 2 * cell);
            }
            // Just before the hit the truth says safe.
            const double before = std::max(0.0, r.t - 1e-4);
            EXPECT_EQ(checker.classify(
                          mm::Configuration{mm::shortWayPoint(scene.dofs, from, to, before)}),
                      Classification::Safe);
            // The map's own answer along the way agrees with its trace.
            EXPECT_EQ(map->classify(mm::shortWayPoint(scene.dofs, from, to, before)),
                      Classification::Safe);
        }
    }
}

TEST(Periodic, AMapFileRecordsTheFlagAndPeriodicFalseRoundTrips) {
    const auto dir = tempDir();
    for (bool periodic : {true, false}) {
        SCOPED_TRACE(periodic ? "periodic" : "periodic: false");
        const mm::Scene scene = periodicBarScene(periodic);
        const auto maps = barMaps(scene);
        for (const auto& map : maps) {
            SCOPED_TRACE(map->method());
            const std::string path = (dir / (map->method() + ".map")).string();
            map->save(path, scene);
            const std::string text = readText(path);
            EXPECT_EQ(text.rfind("orienteer-map 2\n", 0), 0u);
            const std::string line =
                "dof bar.theta rotate z -3.1415926535897931 3.1415926535897931 ";
            EXPECT_NE(text.find(line + (periodic ? "periodic\n" : "bounded\n")), std::string::npos)
                << text.substr(0, 400);
            EXPECT_NE(text.find("dof bar.x translate x -0.5 0.5\n"), std::string::npos);
            const mm::MapFileHeader h = mm::readMapHeader(path);
            ASSERT_EQ(h.dofs.size(), 2u);
            EXPECT_FALSE(h.dofs[0].periodic);
            EXPECT_EQ(h.dofs[1].periodic, periodic);
            const auto loaded = mm::loadMap(path, scene.contentHash);
            const std::vector<double> beyond{0, 0.5 + 2 * kPi}, inside{0, 0.5};
            if (periodic) {
                EXPECT_EQ(loaded->classify(beyond), map->classify(inside));
            } else if (map->method() == "analytic") {
                EXPECT_THROW(loaded->classify(beyond), std::out_of_range); // not wrapped
            }
            EXPECT_EQ(loaded->classify(inside), map->classify(inside));
            bool sawPeriodic = false;
            for (const auto& l : mm::describeMap(path))
                if (l.rfind("dof: bar.theta", 0) == 0)
                    sawPeriodic = l.find(" periodic") != std::string::npos;
            EXPECT_EQ(sawPeriodic, periodic);
        }
    }
    std::filesystem::remove_all(dir);
}

/// `text` with every " periodic" / " bounded" ending a dof line removed and the version set to
/// 1: a map file as the first format wrote it.
std::string asVersion1(std::string text) {
    text.replace(0, std::string("orienteer-map 2").size(), "orienteer-map 1");
    for (const std::string word : {" periodic\n", " bounded\n"})
        for (auto at = text.find(word); at != std::string::npos; at = text.find(word))
            text.replace(at, word.size(), "\n");
    return text;
}

TEST(Periodic, AVersion1MapFileLoadsWithTheDefaultRule) {
    const auto dir = tempDir();
    // Made from the "periodic": false scene, so the rule, not the recorded flag, decides.
    const mm::Scene scene = periodicBarScene(false);
    for (const auto& map : barMaps(scene)) {
        SCOPED_TRACE(map->method());
        const std::string v2 = (dir / "v2.map").string(), v1 = (dir / "v1.map").string();
        map->save(v2, scene);
        const std::string old = asVersion1(readText(v2));
        ASSERT_EQ(old.find("bounded"), std::string::npos);
        std::ofstream(v1, std::ios::binary) << old;
        const mm::MapFileHeader h = mm::readMapHeader(v1);
        EXPECT_EQ(h.version, 1);
        EXPECT_FALSE(h.dofs[0].periodic);
        EXPECT_TRUE(h.dofs[1].periodic); // a rotation spanning a full turn
        const auto loaded = mm::loadMap(v1);
        const mm::InterferenceChecker checker(scene);
        for (double t = -3; t <= 3; t += 0.5) {
            const std::vector<double> q{0.1, t}, turned{0.1, t - 2 * kPi};
            EXPECT_EQ(loaded->classify(turned), map->classify(q)) << t;
            if (map->method() == "analytic") {
                EXPECT_EQ(loaded->classify(turned), checker.classify(mm::Configuration{q})) << t;
            }
        }
        // Written again, it is version 2 with the flag it was read with.
        mm::copyMapWithParameters(v1, v2, {{"note", "rewritten"}});
        const std::string again = readText(v2);
        EXPECT_EQ(again.rfind("orienteer-map 2\n", 0), 0u);
        EXPECT_NE(again.find("3.1415926535897931 periodic\n"), std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

TEST(Periodic, ABadPeriodicWordInAMapFileIsRefusedNamingTheLine) {
    const auto dir = tempDir();
    const mm::Scene scene = periodicBarScene();
    const std::string path = (dir / "bar.map").string();
    mm::PreciseMap::build(scene).save(path, scene);
    const std::string good = readText(path);
    auto refusal = [&](const std::string& from, const std::string& to) {
        std::string bad = good;
        const auto at = bad.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        bad.replace(at, from.size(), to);
        std::ofstream(path, std::ios::binary) << bad;
        try {
            mm::readMapHeader(path);
        } catch (const mm::MapFileError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    std::string e = refusal("3.1415926535897931 periodic\n", "3.1415926535897931 sometimes\n");
    EXPECT_NE(e.find(path + ": line "), std::string::npos) << e;
    EXPECT_NE(e.find("expected 'periodic' or 'bounded' after the DOF range, found 'sometimes'"),
              std::string::npos)
        << e;
    e = refusal("translate x -0.5 0.5\n", "translate x -0.5 0.5 periodic\n");
    EXPECT_NE(e.find("DOF bar.x is marked periodic but is not a rotation spanning a full turn"),
              std::string::npos)
        << e;
    std::filesystem::remove_all(dir);
}

TEST(Periodic, ParsedConfigurationsWrapPeriodicValuesAndStillRefuseOthers) {
    const mm::Scene scene = periodicBarScene();
    const mm::Configuration q = mm::parseConfiguration(scene, "x=0.1,theta=7");
    EXPECT_NEAR(q[1], 7 - 2 * kPi, 1e-15);
    EXPECT_THROW(mm::parseConfiguration(scene, "x=0.6,theta=0"), mm::ConfigError);
    try {
        mm::parseConfiguration(periodicBarScene(false), "x=0,theta=7");
        ADD_FAILURE() << "a bounded rotation's value beyond its range was taken";
    } catch (const mm::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("bar.theta=7 is outside its range"), std::string::npos)
            << e.what();
    }
}

} // namespace
