// The two ground-truth routes agree on every bundled scene: InterferenceChecker (cells, poses and
// pairs of its own) and PieceInterferenceChecker (the mapmakers' pieces, poses and pairs), on
// 2000 seeded random configurations each and on configurations found close to the C-space
// obstacle's surface. A disagreement is allowed only within 1e-6 · scene size of contact by
// either route's own gap (distance, or penetration depth). A scene both routes refuse is skipped
// with the reason; a scene only one refuses fails.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/piece_interference_checker.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <random>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

const fs::path kScenes = fs::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes";

std::vector<std::string> sceneFiles() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(kScenes))
        if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

double gapOf(const CheckReport& r) {
    return r.classification == Classification::Prohibited ? r.worst.penetration : r.worst.distance;
}

class TruthAgreement : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(TruthAgreement, OwnCellsAndMapmakerPiecesAgree) {
    const Scene scene = loadScene((kScenes / GetParam()).string());
    std::optional<InterferenceChecker> own;
    std::optional<PieceInterferenceChecker> pieces;
    std::string ownError, piecesError;
    try {
        own.emplace(scene);
    } catch (const CheckerError& e) {
        ownError = e.what();
    }
    try {
        pieces.emplace(scene);
    } catch (const CheckerError& e) {
        piecesError = e.what();
    }
    if (!own && !pieces) GTEST_SKIP() << "both routes refuse the scene: " << ownError;
    ASSERT_TRUE(own) << "only the own-cell route refuses: " << ownError;
    ASSERT_TRUE(pieces) << "only the piece route refuses: " << piecesError;

    const double band = 1e-6 * scene.size();
    std::mt19937_64 rng(20260101);
    auto draw = [&] {
        Configuration q;
        for (const Dof& d : scene.dofs)
            q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        return q;
    };
    int compared = 0, disagreed = 0, nonSafe = 0;
    double farther = 0; // over allowed disagreements, the larger of the two routes' gaps
    auto compare = [&](const Configuration& q) {
        ++compared;
        const Classification a = own->classify(q), b = pieces->classify(q);
        nonSafe += a != Classification::Safe;
        if (a == b) return;
        ++disagreed;
        const CheckReport ra = own->check(q), rb = pieces->check(q);
        farther = std::max({farther, gapOf(ra), gapOf(rb)});
        EXPECT_TRUE(gapOf(ra) <= band || gapOf(rb) <= band)
            << formatConfiguration(scene, q) << ": own cells " << toString(a) << " (" << ra.worst.a
            << " / " << ra.worst.b << ", distance " << ra.worst.distance << ", penetration "
            << ra.worst.penetration << "), mapmaker pieces " << toString(b) << " (" << rb.worst.a
            << " / " << rb.worst.b << ", distance " << rb.worst.distance << ", penetration "
            << rb.worst.penetration << ")";
    };
    std::vector<Configuration> random;
    for (int i = 0; i < 2000; ++i) {
        random.push_back(draw());
        compare(random.back());
    }
    // Close to the surface: bisect segments between consecutive samples that the own route
    // classes differently, then compare just off the boundary on both sides.
    int probes = 0;
    for (std::size_t i = 1; i < random.size() && probes < 200; ++i) {
        const Configuration &p = random[i - 1], &q = random[i];
        auto at = [&](double t) {
            Configuration c;
            for (std::size_t k = 0; k < p.size(); ++k)
                c.values.push_back(p[k] + t * (q[k] - p[k]));
            return c;
        };
        const bool pSafe = own->classify(p) == Classification::Safe;
        if (pSafe == (own->classify(q) == Classification::Safe)) continue;
        double lo = 0, hi = 1; // classify(at(lo)) is p's side
        for (int k = 0; k < 30; ++k) {
            const double mid = 0.5 * (lo + hi);
            ((own->classify(at(mid)) == Classification::Safe) == pSafe ? lo : hi) = mid;
        }
        ++probes;
        for (double t : {lo - 1e-6, lo, hi, hi + 1e-6})
            compare(at(std::clamp(t, 0.0, 1.0)));
    }
    std::cout << GetParam() << ": " << compared << " configurations (" << probes
              << " surface probes), " << nonSafe << " not safe, " << disagreed
              << " within the band (the other route's gap up to " << farther << "), "
              << own->solverDisagreements()
              << " GJK solver disagreements decided by the separating-axis test\n";
    EXPECT_GT(compared, 2000);
}

INSTANTIATE_TEST_SUITE_P(Scenes, TruthAgreement, ::testing::ValuesIn(sceneFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = fs::path(info.param).stem().string();
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
