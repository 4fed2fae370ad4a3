// Every scene of resources/scenes mapped by the four conservative omnimodel methods (collDetBox,
// collDetBSD, isotropicBSD, L-collDetBSD) and judged on 10^5 random configurations by ground
// truth independent of the kernel: the FCL InterferenceChecker, or for the curved differences
// the checker cannot represent (bitten spheres) a witness search written here. A wrong safe or
// prohibited answer fails the test; so does a map with no decided answer (a test that cannot
// fail) or four merged maps that differ (thesis Figure 5.9).
//
// Omnimodel work grows as 2^(depth·(workspace dims + DOFs)), so a scene with more than three
// DOFs is also mapped over C-space slices: a few DOFs free (one nomad's translations, its
// rotations, a window of two joints), every other DOF pinned to one value chosen so that the
// free DOFs meet both safe and prohibited configurations. A slice is still the scene's own
// omnimodel (every body swept, every SPEC pair), its pinned DOFs ranges of zero width.
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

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
    /// Three Euler angles free: interval rotations over angle cells an affordable depth can
    /// reach may leave every cell contact; the test then still asserts no wrong answer.
    bool mayDecideNothing = false;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.file << " (" << c.slice << ")";
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string s = std::filesystem::path(info.param.file).stem().string() + "_" + info.param.slice;
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return s;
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
                               depthFor(s.dims, rot.size(), false), rot.size() >= 3});
            }
            first += n.dofs.size();
        }
        for (const Manipulator& m : s.manipulators) {
            // Windows of two joints from the hand inwards. With the first joints free, the
            // distal links' interval bounds (lever arms of the whole arm) leave links two
            // apart touching in every cell at an affordable depth, so l0+l1 of a six-link
            // arm decides nothing; the windows from l2 on decide.
            for (std::size_t j = m.links.size() % 2 == 0 && m.links.size() > 4 ? 2 : 0;
                 j < m.links.size(); j += 2) {
                // The other joints stay at the initial configuration (collision-free; a
                // searched pose near a collision leaves every cell contact at this depth).
                std::vector<std::size_t> w{first + j}, rest;
                if (j + 1 < m.links.size()) w.push_back(first + j + 1);
                out.push_back({f.filename().string(),
                               m.name + " " + m.links[j].name +
                                   (w.size() > 1 ? "+" + m.links[j + 1].name : ""),
                               w, rest, depthFor(s.dims, w.size(), true),
                               // 3-D joints: nested interval rotations, as for Euler angles
                               s.dims == 3});
            }
            first += m.links.size();
        }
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
    const Scene scene = checker ? pinned(full, c.free, c.search, *checker) : full;

    const auto t0 = std::chrono::steady_clock::now();
    const Omnimodel om = Omnimodel::fromScene(scene);
    const std::vector<ProjectionMethod> methods = {
        ProjectionMethod::CollDetBox, ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD,
        ProjectionMethod::LCollDetBSD};
    std::vector<std::unique_ptr<CellTree>> maps;
    ProjectionOptions o;
    o.depth = c.depth;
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

    // 10^5 configurations; the truth is computed (in parallel) only where some map decides.
    constexpr std::size_t kSamples = 100000;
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
        if (!c.mayDecideNothing) {
            EXPECT_GT(safe + prohibited, 0u) << methodName(methods[m]) << ": every answer contact";
        }
        if (m == 0)
            std::printf("%-28s %-22s depth %d ws %d: %zu leaves, %s%% contact; of 1e5: %zu safe, "
                        "%zu prohibited; build %.2f s, total %.2f s\n",
                        c.file.c_str(), c.slice.c_str(), c.depth,
                        resolveResolution(om, o).workspaceDepth, maps[m]->leafCount(),
                        maps[m]->stats().entries.at("contact_percent").c_str(), safe, prohibited,
                        buildSeconds, totalSeconds);
    }
}

INSTANTIATE_TEST_SUITE_P(Resources, OmnimodelScenes, ::testing::ValuesIn(cases()), caseName);
