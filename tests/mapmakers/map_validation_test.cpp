// validateMap can fail (map_validation.hpp): maps that are wrong on purpose, built from a real
// precise map of resources/scenes/rectangles.json by changing its answers in regions whose ground
// truth is plain from the geometry, are caught and counted as what they are. The rectangle
// slider (half-diagonal √1.25 < 1.2) reaches no farther than 1.2 from its reference point and
// the block is [2, 4] × [−1, 1], so every configuration with x < −5 is safe, more than 5.8 from
// contact; the fake maps count exactly how many answers they changed.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <string>

namespace orienteer::mapmakers {
namespace {

const Scene& rectangles() {
    static const Scene s =
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
    return s;
}

const PreciseMap& preciseRectangles() {
    static const PreciseMap m = PreciseMap::build(rectangles());
    return m;
}

const InterferenceChecker& checker() {
    static const InterferenceChecker c(rectangles());
    return c;
}

/// A map answering `answer(q)`, with the contact meaning and conservativeness it is given.
/// `changed` counts the answers the function reports as changed from the precise map's.
class FakeMap final : public CSpaceMap {
  public:
    using Answer = std::function<Classification(std::span<const double>, std::atomic<int>&)>;
    FakeMap(ContactMeaning meaning, bool conservative, Answer answer)
        : meaning_(meaning), conservative_(conservative), answer_(std::move(answer)) {}

    std::string method() const override { return "fake"; }
    std::size_t dofCount() const override { return rectangles().dofs.size(); }
    bool conservative() const override { return conservative_; }
    ContactMeaning contactMeaning() const override { return meaning_; }
    Classification classify(std::span<const double> q) const override {
        return answer_(q, changed);
    }
    TraceResult trace(std::span<const double>, std::span<const double>) const override {
        ADD_FAILURE() << "validateMap does not trace";
        return {};
    }
    TraceResult traceProhibited(std::span<const double>, std::span<const double>) const override {
        ADD_FAILURE() << "validateMap does not trace";
        return {};
    }
    MapStats stats() const override { return {}; }

    mutable std::atomic<int> changed{0};

  private:
    ContactMeaning meaning_;
    bool conservative_;
    Answer answer_;
};

ValidationReport validate(const CSpaceMap& map) {
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(20000);
    o.seed = 7;
    return validateMap(rectangles(), map, checker(), o);
}

Classification allContact(std::span<const double>, std::atomic<int>& changed) {
    ++changed;
    return Classification::Contact;
}

/// The precise map's answer, `instead` where x < −5 (all safe far from contact there).
FakeMap::Answer farLeftAnswers(Classification instead) {
    return [instead](std::span<const double> q, std::atomic<int>& changed) {
        if (q[0] >= -5) return preciseRectangles().classify(q);
        ++changed;
        return instead;
    };
}

TEST(MapValidation, APreciseMapValidatesWithNoSpuriousContact) {
    const ValidationReport r = validate(preciseRectangles());
    // Both answers occur, so the comparison could fail either way.
    EXPECT_GT(r.prohibited, r.samples / 100);
    EXPECT_TRUE(r.valid());
    EXPECT_FALSE(r.fails());
    EXPECT_EQ(r.wrongSafe + r.wrongProhibited + r.spuriousContact, 0u);
    EXPECT_LE(r.largestGap, 1e-6);
    EXPECT_LT(r.contactFraction(), 0.001); // contact is a surface: measure zero
}

TEST(MapValidation, APreciseMapAnsweringContactEverywhereIsInvalid) {
    const FakeMap map(ContactMeaning::Surface, true, allContact);
    const ValidationReport r = validate(map);
    EXPECT_DOUBLE_EQ(r.contactFraction(), 1.0);
    // Random configurations of this scene lie in contact with probability zero.
    EXPECT_GE(r.spuriousContact, r.samples - r.samples / 1000);
    EXPECT_EQ(r.wrong(), r.spuriousContact);
    EXPECT_FALSE(r.valid());
    EXPECT_TRUE(r.fails());
    ASSERT_FALSE(r.kept.empty());
    EXPECT_EQ(r.kept.front().kind, DisagreementKind::SpuriousContact);
    EXPECT_TRUE(r.kept.front().wrong);
}

TEST(MapValidation, AnApproximateMapAnsweringContactEverywhereIsUndecidedNotWrong) {
    const FakeMap map(ContactMeaning::Undecided, true, allContact);
    const ValidationReport r = validate(map);
    EXPECT_TRUE(r.valid());
    EXPECT_FALSE(r.fails());
    EXPECT_DOUBLE_EQ(r.contactFraction(), 1.0);
    EXPECT_DOUBLE_EQ(r.decidedFraction(), 0.0);
    EXPECT_GE(r.spuriousFraction(), 0.999);
    EXPECT_EQ(r.spuriousContact + r.withinBand + r.agree, r.samples);
}

TEST(MapValidation, SpuriousContactsOfAnApproximateMapAreCountedExactly) {
    const FakeMap map(ContactMeaning::Undecided, true, farLeftAnswers(Classification::Contact));
    const ValidationReport r = validate(map);
    ASSERT_GT(map.changed.load(), 0);
    // x < −5 is 4/18 of the x range.
    EXPECT_NEAR(double(map.changed.load()) / r.samples, 4.0 / 18, 0.03);
    EXPECT_EQ(r.spuriousContact, static_cast<std::size_t>(map.changed.load()));
    EXPECT_DOUBLE_EQ(r.spuriousFraction(), double(map.changed.load()) / r.samples);
    EXPECT_GE(r.contactAnswers, r.spuriousContact);
    EXPECT_TRUE(r.valid());
    // The same answers from a precise map are wrong.
    const FakeMap precise(ContactMeaning::Surface, true, farLeftAnswers(Classification::Contact));
    const ValidationReport p = validate(precise);
    EXPECT_EQ(p.spuriousContact, r.spuriousContact);
    EXPECT_EQ(p.wrong(), p.spuriousContact);
    EXPECT_TRUE(p.fails());
}

TEST(MapValidation, WrongProhibitedOnOneSideIsCaught) {
    const FakeMap map(ContactMeaning::Undecided, true, farLeftAnswers(Classification::Prohibited));
    const ValidationReport r = validate(map);
    ASSERT_GT(map.changed.load(), 0);
    EXPECT_EQ(r.wrongProhibited, static_cast<std::size_t>(map.changed.load()));
    EXPECT_EQ(r.wrongSafe, 0u);
    EXPECT_FALSE(r.valid());
    EXPECT_TRUE(r.fails());
    ASSERT_FALSE(r.kept.empty());
    EXPECT_EQ(r.kept.front().kind, DisagreementKind::WrongProhibited);
    EXPECT_LT(r.kept.front().q[0], -5);
    EXPECT_GT(r.kept.front().gap, 5.8);
}

TEST(MapValidation, WrongSafeInsideTheObstacleIsCaught) {
    // Safe wherever the precise map says prohibited with the slider's reference point above the
    // block's midline: those configurations overlap the block.
    const FakeMap map(ContactMeaning::Surface, true,
                      [](std::span<const double> q, std::atomic<int>& changed) {
                          const Classification c = preciseRectangles().classify(q);
                          if (c != Classification::Prohibited || q[1] <= 0) return c;
                          ++changed;
                          return Classification::Safe;
                      });
    const ValidationReport r = validate(map);
    ASSERT_GT(map.changed.load(), 10);
    // A changed answer within 1e-6 of the surface is within band, not wrong (a share of
    // measure zero; allowed for one in a hundred).
    EXPECT_LE(r.wrongSafe, static_cast<std::size_t>(map.changed.load()));
    EXPECT_GE(r.wrongSafe, static_cast<std::size_t>(map.changed.load()) * 99 / 100);
    EXPECT_EQ(r.wrongProhibited, 0u);
    EXPECT_TRUE(r.fails());
}

TEST(MapValidation, WrongAnswersOfANonConservativeMapAreReportedButDoNotFail) {
    const FakeMap map(ContactMeaning::Undecided, false, farLeftAnswers(Classification::Prohibited));
    const ValidationReport r = validate(map);
    EXPECT_GT(r.wrongProhibited, 0u);
    EXPECT_FALSE(r.valid());
    EXPECT_FALSE(r.fails());
}

} // namespace
} // namespace orienteer::mapmakers
