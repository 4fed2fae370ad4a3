// Every scene of resources/scenes mapped by the four conservative omnimodel methods (collDetBox,
// collDetBSD, isotropicBSD, L-collDetBSD) and judged on 10^5 random configurations by ground
// truth independent of the kernel: the FCL InterferenceChecker, or for the curved differences
// the checker cannot represent (bitten spheres) a witness search written here. A wrong safe or
// prohibited answer fails the test; so does a map that decides (answers safe or prohibited) less
// than its case's minimum share of the samples (kExpected: a map that answers contact
// everywhere cannot pass), or four merged maps that differ (thesis Figure 5.9).
//
// Omnimodel work grows as 2^(depth·(workspace dims + DOFs)), so a scene with more than three
// DOFs is also mapped over C-space slices: a few DOFs free (one nomad's translations, its
// rotations, two joints of an arm), every other DOF pinned to one value chosen so that the
// free DOFs meet both safe and prohibited configurations; where the free DOFs' full ranges
// decide nothing at an affordable depth, they range over a window about the initial values. A slice
// is still the scene's own omnimodel (every body swept, every collision pair (docs/scene-format.md
// "Collisions")), its pinned DOFs ranges of zero width.
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

std::filesystem::path scenesDir() {
    return std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources/scenes";
}

// ---------------------------------------------------------------------------------------------
// Ground truth for a ball nomad against a ball with balls subtracted (bitten_sphere_*.json),
// which FCL cannot represent. Interiors overlap exactly when some point p has |p − c| < r,
// |p − a| < R and |p − b_i| > ρ_i for every bite; such a witness is searched on a lattice in
// the nomad's ball. A prohibited map cell holds a solid workspace box of the workspace
// resolution for every configuration in it, so a lattice finer than that box cannot miss it.
struct BittenOracle {
    int dims = 2;
    double nomadRadius = 0;
    Eigen::Vector3d nomadCentre = Eigen::Vector3d::Zero();
    Eigen::Vector3d ballCentre = Eigen::Vector3d::Zero();
    double ballRadius = 0;
    std::vector<std::pair<Eigen::Vector3d, double>> bites;
    double step = 0.05;

    /// Nullopt unless the scene is one translating ball nomad and one (ball − balls) obstacle.
    static std::optional<BittenOracle> of(const Scene& s) {
        if (s.nomads.size() != 1 || s.obstacles.size() != 1 || !s.manipulators.empty())
            return std::nullopt;
        const Nomad& n = s.nomads[0];
        if (n.shape.kind != Shape::Kind::Ball) return std::nullopt;
        for (const Dof& d : n.dofs)
            if (d.type != DofType::Translate) return std::nullopt;
        BittenOracle o;
        o.dims = s.dims;
        o.nomadRadius = n.shape.radius;
        o.nomadCentre = n.shape.center;
        const Shape* sh = &s.obstacles[0].shape;
        while (sh->kind == Shape::Kind::Difference) {
            if (sh->children[1].kind != Shape::Kind::Ball) return std::nullopt;
            o.bites.emplace_back(sh->children[1].center, sh->children[1].radius);
            sh = &sh->children[0];
        }
        if (sh->kind != Shape::Kind::Ball || o.bites.empty()) return std::nullopt;
        o.ballCentre = sh->center;
        o.ballRadius = sh->radius;
        // The obstacle must lie inside the workspace box (it is clipped to it otherwise).
        for (int k = 0; k < s.dims; ++k)
            if (o.ballCentre[k] - o.ballRadius < s.boxLo[k] ||
                o.ballCentre[k] + o.ballRadius > s.boxHi[k])
                return std::nullopt;
        return o;
    }

    bool witness(const Eigen::Vector3d& p, const Eigen::Vector3d& c) const {
        if ((p - c).norm() >= nomadRadius || (p - ballCentre).norm() >= ballRadius) return false;
        for (const auto& [b, rho] : bites)
            if ((p - b).norm() <= rho) return false;
        return true;
    }

    /// Prohibited when a witness exists; otherwise safe (contact has measure zero here).
    Classification classify(const Scene& s, const Configuration& q) const {
        Eigen::Vector3d c = nomadCentre;
        for (std::size_t i = 0; i < s.dofs.size(); ++i)
            c[static_cast<int>(s.dofs[i].axis)] += q.values[i];
        if ((c - ballCentre).norm() >= nomadRadius + ballRadius) return Classification::Safe;
        const int n = static_cast<int>(std::ceil(nomadRadius / step));
        const int nz = dims == 3 ? n : 0;
        for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
                for (int k = -nz; k <= nz; ++k)
                    if (witness(c + step * Eigen::Vector3d(i, j, k), c))
                        return Classification::Prohibited;
        return Classification::Safe;
    }
};

// ---------------------------------------------------------------------------------------------
struct Case {
    std::string file;
    std::string slice;             ///< "all DOFs" or what is free
    std::vector<std::size_t> free; ///< DOF indices free in the slice (every DOF for "all DOFs")
    /// Pinned DOFs of the free body itself, placed by search; other bodies keep their initial
    /// (collision-free, well apart) configuration.
    std::vector<std::size_t> search;
    int depth = 0;
    /// > 0: every free DOF ranges over initial ± window only (clipped to its range), and the
    /// DOFs in `windowSearch` are searched too.
    double window = 0;
    std::vector<std::size_t> windowSearch = {};
    std::size_t index = 0; ///< position in cases()
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.file << " (" << c.slice;
    if (c.window > 0) *os << ", initial ± " << c.window;
    *os << ")";
}

std::string caseName(const Case& c) {
    std::string s = std::filesystem::path(c.file).stem().string() + "_" + c.slice;
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return s;
}

std::string testName(const ::testing::TestParamInfo<Case>& info) {
    return caseName(info.param);
}

// ---------------------------------------------------------------------------------------------
// What every case must decide: a minimum share of decided (safe + prohibited) answers among the
// samples, for each of the four methods (their merged maps are identical), at the depth the
// case is mapped to (depthFor; a case whose depth changes must be measured again).
//
// `measured` is the share the maps decided when the minimum was chosen (collDetBox, 10^5
// samples, the depths below, December 2026); `minimum` is half of it (rounded down), so a map
// that loses half of what it decides fails, while sampling noise (a tenth of the samples under
// the sanitizers: ±0.5 % at worst) never does.
//
// `window` > 0: over the full ranges of a 3-D arm's yaw and pitch joints, of the first two
// joints of a six-link arm, or of all three joints of the three-link arm, interval bounds leave
// every cell contact at an affordable depth (nested interval rotations over coarse angle cells; the
// distal links' bounds carry the lever arm of the whole arm, so links two apart touch in every
// cell). Those cases map a window of initial ± window radians instead, with the arm's other joints
// placed by search (pinned(): the pose among 200 for which the window meets safe and prohibited
// most evenly) and a workspace two levels finer than the C depth; that decides a real share at the
// same C depth.
struct Expectation {
    const char* name; ///< caseName
    int depth;
    double window;
    double measured, minimum;
};

const Expectation kExpected[] = {
    // name (caseName), depth, window (rad), measured share, minimum share
    {"arm_and_nomad_2d_carrier_free", 4, 0, 0.294, 0.147},
    {"arm_and_nomad_2d_arm_l0_l1", 6, 0, 0.794, 0.397},
    {"big_spheres_2d_all_DOFs", 7, 0, 0.935, 0.467},
    {"big_spheres_3d_all_DOFs", 3, 0, 0.127, 0.063},
    {"bitten_sphere_2d_all_DOFs", 7, 0, 0.97, 0.485},
    {"bitten_sphere_3d_all_DOFs", 3, 0, 0.733, 0.366},
    {"cuboids_cuboid_translations", 3, 0, 0.795, 0.397},
    {"cuboids_cuboid_rotations", 3, 0, 0.374, 0.187},
    {"hammers_pivots_2d_all_DOFs", 7, 0, 0.85, 0.425},
    {"housing_catch_2d_all_DOFs", 4, 0, 0.335, 0.167},
    {"housing_catch_3d_all_DOFs", 2, 0, 0.5, 0.25},
    {"housing_catch_3d_catch_translations", 3, 0, 0.593, 0.296},
    {"housing_catch_3d_catch_rotations", 7, 0, 0.595, 0.297},
    {"housing_catch_2d_polygonised_all_DOFs", 4, 0, 0.314, 0.157},
    {"housing_catch_3d_6dof_catch_translations", 3, 0, 0.585, 0.292},
    {"housing_catch_3d_polygonised_catch_translations", 3, 0, 0.556, 0.278},
    {"indexing_2d_all_DOFs", 7, 0, 0.839, 0.419},
    {"indexing_cycles_2d_all_DOFs", 4, 0, 0.288, 0.144},
    {"medium_spheres_2d_all_DOFs", 7, 0, 0.964, 0.482},
    {"medium_spheres_3d_all_DOFs", 3, 0, 0.686, 0.343},
    {"mixed_nomads_3d_block_translations", 3, 0, 0.473, 0.236},
    {"mixed_nomads_3d_block_rotations", 7, 0, 0.499, 0.249},
    {"mixed_nomads_3d_plate_translations", 4, 0, 0.611, 0.305},
    {"mixed_nomads_3d_plate_rotations", 4, 0, 0.0873, 0.043},
    {"plunger_heads_3d_plunger_head_translations", 3, 0, 0.8, 0.4},
    {"plunger_shaft_3d_plunger_translations", 3, 0, 0.24, 0.12},
    {"prismatic_arm_all_DOFs", 4, 0, 0.233, 0.116},
    {"rectangles_all_DOFs", 4, 0, 0.858, 0.429},
    {"six_axis_arm_arm_shoulder_pan_shoulder_lift", 4, 0.25, 0.57, 0.285},
    {"six_axis_arm_arm_elbow_wrist_1", 4, 0, 0.44, 0.22},
    {"six_axis_arm_arm_wrist_2_wrist_3", 4, 0, 0.977, 0.488},
    {"six_link_arm_arm_l0_l1", 6, 0.25, 0.779, 0.389},
    {"six_link_arm_arm_l2_l3", 6, 0, 0.815, 0.407},
    {"six_link_arm_arm_l4_l5", 6, 0, 0.878, 0.439},
    {"six_link_arm_nonconvex_arm_l0_l1", 6, 0.25, 0.695, 0.347},
    {"six_link_arm_nonconvex_arm_l2_l3", 6, 0, 0.0249, 0.012},
    {"six_link_arm_nonconvex_arm_l4_l5", 6, 0, 0.468, 0.234},
    {"six_nomads_2d_n1_free", 4, 0, 0.257, 0.128},
    {"six_nomads_2d_n2_free", 4, 0, 0.169, 0.084},
    {"six_nomads_2d_n3_free", 4, 0, 0.132, 0.066},
    {"six_nomads_2d_n4_free", 4, 0, 0.291, 0.145},
    {"six_nomads_2d_n5_free", 4, 0, 0.261, 0.13},
    {"six_nomads_2d_n6_free", 4, 0, 0.229, 0.114},
    {"small_spheres_2d_all_DOFs", 7, 0, 0.989, 0.494},
    {"small_spheres_3d_all_DOFs", 3, 0, 0.984, 0.492},
    {"spatial_arm_3d_arm_yaw_pitch", 4, 0.25, 0.996, 0.498},
    {"spatial_arm_3d_arm_roll_slide", 4, 0, 1, 0.5},
    {"three_link_arm_all_DOFs", 4, 0.25, 0.521, 0.26},
    {"touch_latch_2d_all_DOFs", 7, 0, 0.967, 0.483},
    {"touch_latch_rocker_2d_all_DOFs", 7, 0, 0.851, 0.425},
    {"touch_latch_rocker_ramped_2d_all_DOFs", 7, 0, 0.857, 0.428},
    {"two_arms_2d_left_l0_l1", 6, 0, 0.892, 0.446},
    {"two_arms_2d_right_l0_l1", 6, 0, 0.93, 0.465},
    {"two_link_arm_all_DOFs", 6, 0, 0.828, 0.414},
    {"two_link_arm_nonconvex_all_DOFs", 6, 0, 0.764, 0.382},
    {"two_link_arm_self_all_DOFs", 6, 0, 0.115, 0.057},
    {"two_nomads_3d_a_translations", 3, 0, 0.124, 0.062},
    {"two_nomads_3d_b_translations", 3, 0, 0.281, 0.14},
    {"two_rotating_nomads_all_DOFs", 7, 0, 0.788, 0.394},
    {"two_translating_nomads_all_DOFs", 7, 0, 0.987, 0.493},
};

// Limit: a nomad's three Euler angles over their full ranges decide nothing at the depth a test
// can afford (C depth 3 in six omnimodel dimensions: every cell contact, one merged leaf) for
// plunger_shaft_3d, plunger_heads_3d, both 6-DOF housing & catch scenes and both nomads of
// two_nomads_3d, and a window of ±0.25 rad
// (workspace two levels finer) does not help: it stays all contact, or meets no obstacle. Only
// cuboids' rotations decide (kExpected). These cases are not run; their translations are.
const char* const kUndecidable[] = {
    "housing_catch_3d_6dof_catch_rotations",
    "housing_catch_3d_polygonised_catch_rotations",
    "plunger_heads_3d_plunger_head_rotations",
    "plunger_shaft_3d_plunger_rotations",
    "two_nomads_3d_a_rotations",
    "two_nomads_3d_b_rotations",
};

const Expectation* expectationOf(const std::string& name) {
    for (const Expectation& e : kExpected)
        if (name == e.name) return &e;
    return nullptr;
}

/// C depth for a map whose omnimodel has workspace dims + free DOFs dimensions: the deepest that
/// keeps four maps of it around a second or two on one core.
int depthFor(int dims, std::size_t freeDofs, bool manipulator) {
    const std::size_t n = static_cast<std::size_t>(dims) + freeDofs;
    if (n <= 4) return manipulator ? 6 : 7;
    if (n == 5) return 4;
    if (n == 6) return 3;
    return 1;
}

std::vector<Case> cases() {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(scenesDir()))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<Case> out;
    for (const auto& f : files) {
        const Scene s = loadScene(f.string());
        // Scenes with design parameters are mapped over them in design_omnimodel_test.cpp
        // (against the concrete designs as well as the FCL route).
        if (!s.parameters.empty()) continue;
        const bool arm = !s.manipulators.empty();
        const std::size_t nd = s.dofs.size();
        std::vector<std::size_t> every(nd);
        for (std::size_t i = 0; i < nd; ++i)
            every[i] = i;
        if (nd <= 3) {
            out.push_back(
                {f.filename().string(), "all DOFs", every, {}, depthFor(s.dims, nd, arm)});
            continue;
        }
        // The whole C-space too, coarsely, while that decides anything at an affordable depth
        // (beyond one rotation, interval rotations over a coarse angle cell decide nothing).
        if (nd == 4 && !arm) out.push_back({f.filename().string(), "all DOFs", every, {}, 2});
        std::size_t first = 0;
        for (const Nomad& n : s.nomads) {
            std::vector<std::size_t> tr, rot;
            for (std::size_t i = 0; i < n.dofs.size(); ++i)
                (n.dofs[i].type == DofType::Translate ? tr : rot).push_back(first + i);
            if (n.dofs.size() <= 3) {
                std::vector<std::size_t> all(tr);
                all.insert(all.end(), rot.begin(), rot.end());
                std::sort(all.begin(), all.end());
                out.push_back({f.filename().string(),
                               n.name + " free",
                               all,
                               {},
                               depthFor(s.dims, all.size(), false)});
            } else {
                out.push_back({f.filename().string(), n.name + " translations", tr, rot,
                               depthFor(s.dims, tr.size(), false)});
                out.push_back({f.filename().string(), n.name + " rotations", rot, tr,
                               depthFor(s.dims, rot.size(), false)});
            }
            first += n.dofs.size();
        }
        for (const Manipulator& m : s.manipulators) {
            // Two joints at a time from the base outwards. The other joints stay at the initial
            // configuration (collision-free; over a full joint range, a searched pose near a
            // collision leaves every cell contact at this depth) unless the case maps a window
            // (kExpected), where they are searched.
            // The arm's DOFs (its links but fixed ones, a URDF's root).
            const std::size_t n = m.dofCount();
            for (std::size_t j = 0; j < n; j += 2) {
                std::vector<std::size_t> w{first + j}, rest;
                if (j + 1 < n) w.push_back(first + j + 1);
                for (std::size_t k = 0; k < n; ++k)
                    if (k != j && k != j + 1) rest.push_back(first + k);
                out.push_back({f.filename().string(),
                               m.name + " " + s.dofs[first + j].name +
                                   (w.size() > 1 ? "+" + s.dofs[first + j + 1].name : ""),
                               w,
                               {},
                               depthFor(s.dims, w.size(), true),
                               0,
                               rest});
            }
            first += n;
        }
    }
    std::erase_if(out, [](const Case& c) {
        return std::find(std::begin(kUndecidable), std::end(kUndecidable), caseName(c)) !=
               std::end(kUndecidable);
    });
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i].index = i;
    for (Case& c : out)
        if (const Expectation* e = expectationOf(caseName(c)); e && e->window > 0) {
            c.window = e->window;
            c.search.insert(c.search.end(), c.windowSearch.begin(), c.windowSearch.end());
        }
    return out;
}

Configuration randomIn(const Scene& s, std::mt19937_64& rng) {
    Configuration q;
    for (const Dof& d : s.dofs)
        q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
    return q;
}

/// Pins every DOF not in `free` (zero-width range): those in `search` at the values, among 200
/// random candidates, for which random free values meet safe and prohibited most evenly; the
/// rest at the scene's initial configuration.
Scene pinned(const Scene& scene, const std::vector<std::size_t>& free,
             const std::vector<std::size_t>& search, const InterferenceChecker& checker) {
    if (free.size() == scene.dofs.size()) return scene;
    std::mt19937_64 rng(17);
    const Configuration initial = initialConfiguration(scene);
    Configuration best = initial;
    int bestScore = -1;
    for (int c = 0; c < (search.empty() ? 0 : 200); ++c) {
        Configuration pin = initial;
        const Configuration r0 = randomIn(scene, rng);
        for (std::size_t k : search)
            pin.values[k] = r0.values[k];
        int safe = 0, prohibited = 0;
        for (int i = 0; i < 50; ++i) {
            Configuration q = pin;
            const Configuration r = randomIn(scene, rng);
            for (std::size_t k : free)
                q.values[k] = r.values[k];
            const Classification t = checker.classify(q);
            safe += t == Classification::Safe;
            prohibited += t == Classification::Prohibited;
        }
        if (std::min(safe, prohibited) > bestScore) {
            bestScore = std::min(safe, prohibited);
            best = pin;
        }
    }
    Scene s = scene;
    for (std::size_t k = 0; k < s.dofs.size(); ++k)
        if (std::find(free.begin(), free.end(), k) == free.end())
            s.dofs[k].lo = s.dofs[k].hi = best.values[k];
    return s;
}

/// Every DOF in `free` ranges over initial ± window only (clipped to its range); window ≤ 0
/// leaves the scene as it is.
Scene windowed(const Scene& scene, const std::vector<std::size_t>& free, double window) {
    Scene s = scene;
    if (window <= 0) return s;
    const Configuration initial = initialConfiguration(scene);
    for (std::size_t k : free) {
        s.dofs[k].lo = std::max(scene.dofs[k].lo, initial.values[k] - window);
        s.dofs[k].hi = std::min(scene.dofs[k].hi, initial.values[k] + window);
    }
    return s;
}

class OmnimodelScenes : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(OmnimodelScenes, ConservativeMethodsMakeNoWrongSafeOrProhibitedAnswer) {
    const Case& c = GetParam();
    const Scene full = loadScene((scenesDir() / c.file).string());
    std::unique_ptr<InterferenceChecker> checker;
    std::optional<BittenOracle> bitten;
    try {
        checker = std::make_unique<InterferenceChecker>(full);
    } catch (const CheckerError& e) {
        bitten = BittenOracle::of(full);
        ASSERT_TRUE(bitten) << c.file << ": no ground truth for this geometry: " << e.what();
    }
    const Expectation missing{"", c.depth, 0, 0, 1.0};
    const Expectation* expected = expectationOf(caseName(c));
    if (!expected) {
        ADD_FAILURE() << caseName(c)
                      << ": no minimum decided share in kExpected; measure it (the line this "
                         "test prints) and add one";
        expected = &missing;
    }
    EXPECT_EQ(c.depth, expected->depth)
        << "the depth changed since the minimum was measured: measure it again";
    const Scene inWindow = windowed(full, c.free, c.window);
    const Scene scene = checker ? pinned(inWindow, c.free, c.search, *checker) : inWindow;

    const auto t0 = std::chrono::steady_clock::now();
    const Omnimodel om = Omnimodel::fromScene(scene);
    std::vector<ProjectionMethod> methods = {
        ProjectionMethod::CollDetBox, ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD,
        ProjectionMethod::LCollDetBSD};
    // Under the sanitizers map building is 6x slower and four maps of every case would take most
    // of an hour on two cores: each case builds one method there, the methods in turn, so every
    // method still runs instrumented on a quarter of the scenes (the comparison of the four
    // merged maps runs in the normal build).
    if (orienteer::test::kSanitized) methods = {methods[c.index % methods.size()]};
    std::vector<std::unique_ptr<CellTree>> maps;
    ProjectionOptions o;
    o.depth = c.depth;
    if (c.window > 0) o.workspaceDepth = c.depth + 2; // kExpected: `window`
    o.threads = 2;
    for (ProjectionMethod m : methods) {
        o.method = m;
        maps.push_back(project(om, o));
    }
    if (bitten) bitten->step = std::min(0.05, resolveResolution(om, o).workspaceSide / 3);
    const double buildSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t i = 1; i < maps.size(); ++i)
        EXPECT_TRUE(maps[i]->sameCells(*maps[0]))
            << methodName(methods[i]) << " and collDetBox give different merged maps";

    // 10^5 configurations (a tenth under the sanitizers); the truth is computed (in parallel)
    // only where some map decides.
    const std::size_t kSamples = orienteer::test::sampleBudget(100000);
    std::mt19937_64 rng(5);
    std::vector<Configuration> qs(kSamples);
    std::vector<std::array<Classification, 4>> answers(kSamples);
    std::vector<char> decided(kSamples, 0);
    for (std::size_t i = 0; i < kSamples; ++i) {
        qs[i] = randomIn(scene, rng);
        for (std::size_t m = 0; m < maps.size(); ++m) {
            answers[i][m] = maps[m]->classify(qs[i].values);
            decided[i] |= answers[i][m] != Classification::Contact;
        }
    }
    std::vector<Classification> truth(kSamples, Classification::Contact);
    oneapi::tbb::parallel_for(std::size_t{0}, kSamples, [&](std::size_t i) {
        if (decided[i])
            truth[i] = checker ? checker->classify(qs[i]) : bitten->classify(scene, qs[i]);
    });
    const double totalSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    for (std::size_t m = 0; m < maps.size(); ++m) {
        std::size_t safe = 0, prohibited = 0, wrong = 0;
        for (std::size_t i = 0; i < kSamples; ++i) {
            const Classification a = answers[i][m];
            if (a == Classification::Contact) continue;
            (a == Classification::Safe ? safe : prohibited)++;
            if (truth[i] != a) {
                if (++wrong <= 3)
                    ADD_FAILURE() << methodName(methods[m]) << " says " << toString(a) << ", truth "
                                  << toString(truth[i]) << " at "
                                  << formatConfiguration(scene, qs[i]);
            }
        }
        EXPECT_EQ(wrong, 0u) << methodName(methods[m]);
        const double decidedShare = double(safe + prohibited) / double(kSamples);
        EXPECT_GE(decidedShare, expected->minimum)
            << methodName(methods[m]) << " decides " << decidedShare << " of the samples";
        if (m == 0)
            std::printf("%-28s %-26s depth %d ws %d window %g: %zu leaves, %s%% contact; of %zu: "
                        "%zu safe, %zu prohibited, decided %.3f (minimum %.3f); build %.2f s, "
                        "total %.2f s\n",
                        c.file.c_str(), c.slice.c_str(), c.depth,
                        resolveResolution(om, o).workspaceDepth, c.window, maps[m]->leafCount(),
                        maps[m]->stats().entries.at("contact_percent").c_str(), kSamples, safe,
                        prohibited, decidedShare, expected->minimum, buildSeconds, totalSeconds);
    }
}

INSTANTIATE_TEST_SUITE_P(Resources, OmnimodelScenes, ::testing::ValuesIn(cases()), testName);
