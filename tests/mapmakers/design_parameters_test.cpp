// Design parameters (docs/scene-format.md "Design parameters", thesis §9.7): parsing of
// `parameters` and affine expressions with the errors' JSON paths; parameters as the last map
// dimensions; the analytic map over a parameter against the concrete designs (designAt) and
// against the independent FCL ground truth; hand cases whose threshold in the parameter is known
// in closed form.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/affine_expression.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"
#include "util/scene_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace orienteer::mapmakers;

namespace {

const std::filesystem::path kScenes =
    std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes";

// A wall rising from the floor to height "top", a unit box nomad moving in x and y; `extra` is
// spliced into the top level (e.g. "parameters").
std::string wallScene(const std::string& top, const std::string& extra) {
    return R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},)" + extra + R"(
      "obstacles":[{"name":"wall","shape":{"box":[[-1,1],[-9,)" +
           top + R"(]]}}],
      "nomads":[{"name":"n","shape":{"box":[[-0.5,0.5],[-0.5,0.5]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-8,9]}],
        "initial":{"x":-5}}]})";
}

const std::string kHeight = R"("parameters":[{"name":"h","range":[-2,2],"value":0.5}],)";

Classification classifyAt(const CSpaceMap& map, std::vector<double> q) {
    return map.classify(q);
}

} // namespace

TEST(AffineExpression, ParsesAffineForms) {
    const AffineForm a = parseAffine("2 - w/4");
    EXPECT_DOUBLE_EQ(a.constant, 2);
    EXPECT_DOUBLE_EQ(a.coef.at("w"), -0.25);
    const AffineForm b = parseAffine("-(w - 2*h)/2 + 3*(1 + w)");
    EXPECT_DOUBLE_EQ(b.constant, 3);
    EXPECT_DOUBLE_EQ(b.coef.at("w"), 2.5);
    EXPECT_DOUBLE_EQ(b.coef.at("h"), 1);
    EXPECT_TRUE(parseAffine("w - w").isConstant());
    EXPECT_DOUBLE_EQ(parseAffine("1e-1 * 20").constant, 2);
}

TEST(AffineExpression, RefusesWhatIsNotAffine) {
    auto error = [](const char* text) {
        try {
            parseAffine(text);
        } catch (const ExpressionError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_NE(error("w*h").find("product of parameters"), std::string::npos);
    EXPECT_NE(error("(1 + w) * (2 - w)").find("product of parameters"), std::string::npos);
    EXPECT_NE(error("1/w").find("division by a parameter"), std::string::npos);
    EXPECT_NE(error("w/0").find("division by zero"), std::string::npos);
    EXPECT_NE(error("2 +").find("missing a number"), std::string::npos);
    EXPECT_NE(error("(w").find("missing ')'"), std::string::npos);
    EXPECT_NE(error("w $ 2").find("unexpected '$'"), std::string::npos);
    EXPECT_NE(error("").find("missing a number"), std::string::npos);
}

TEST(DesignParameters, ParametersAreDimensionsAfterEveryDof) {
    const Scene s = parseScene(wallScene("\"h - 1\"", kHeight), "t.json");
    ASSERT_EQ(s.parameters.size(), 1u);
    ASSERT_EQ(s.dofs.size(), 3u);
    EXPECT_EQ(s.dofs[2].fullName, "param.h");
    EXPECT_EQ(s.dofs[2].type, DofType::Parameter);
    EXPECT_EQ(s.firstParameter(), 2u);
    EXPECT_DOUBLE_EQ(s.obstacles[0].shape.hi.y(), -0.5); // read at value 0.5
    EXPECT_EQ(initialConfiguration(s).values, (std::vector<double>{-5, 0, 0.5}));
    const Configuration q = parseConfiguration(s, "x=1,y=2,h=-1");
    EXPECT_DOUBLE_EQ(q[2], -1);
    EXPECT_THROW(parseConfiguration(s, "x=1,y=2,param.h=3"), ConfigError);

    const Scene fixed = designAt(s, {{"h", 1.5}});
    EXPECT_TRUE(fixed.parameters.empty());
    EXPECT_EQ(fixed.dofs.size(), 2u);
    EXPECT_DOUBLE_EQ(fixed.obstacles[0].shape.hi.y(), 0.5);
    EXPECT_NE(fixed.contentHash, s.contentHash);
    EXPECT_NE(designAt(s, {{"h", 1.0}}).contentHash, fixed.contentHash);
}

TEST(DesignParameters, ErrorsNameTheJsonPath) {
    EXPECT_ERROR(wallScene("\"q + 1\"", kHeight), "t.json: obstacles[0].shape.box[1][1]",
                 "unknown parameter 'q'", "parameters: h");
    EXPECT_ERROR(wallScene("\"h + 1\"", ""), "obstacles[0].shape.box[1][1]",
                 "unknown parameter 'h'", "no \"parameters\"");
    EXPECT_ERROR(wallScene("\"h*h\"", kHeight), "obstacles[0].shape.box[1][1]",
                 "product of parameters");
    EXPECT_ERROR(wallScene("\"2 *\"", kHeight), "obstacles[0].shape.box[1][1]",
                 "expected an affine expression");
    EXPECT_ERROR(wallScene("1", kHeight), "parameters[0].name",
                 "parameter 'h' is used by no shape");
    EXPECT_ERROR(wallScene("\"h\"", R"("parameters":[{"name":"h","range":[-2,2],"value":3}],)"),
                 "parameters[0].value", "outside the range [-2, 2]");
    EXPECT_ERROR(wallScene("\"h\"", R"("parameters":[{"name":"h","range":[2,-2]}],)"),
                 "parameters[0].range", "lo < hi");
    EXPECT_ERROR(wallScene("\"h\"", R"("parameters":[{"name":"h","range":[-2,2],"step":1}],)"),
                 "parameters[0].step", "unknown key 'step'");
    EXPECT_ERROR(wallScene("\"h\"", R"("parameters":[{"name":"2h","range":[-2,2]}],)"),
                 "parameters[0].name", "start with a letter");
    EXPECT_ERROR(wallScene("\"h\"", R"("parameters":[{"name":"h","range":[-2,2]},
                                                      {"name":"h","range":[0,1]}],)"),
                 "parameters[1].name", "duplicate parameter name 'h'");
    // Valid at the value, inverted at the low end of the range: lo = -9 > h - 8 at h = -2.
    EXPECT_ERROR(wallScene("\"h - 8\"", kHeight), "obstacles[0].shape.box[1]", "inverted box",
                 "in the design param.h=-2");
    // Expressions belong to shapes only.
    const std::string dofRange = R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},)" + kHeight +
                                 R"("nomads":[{"name":"n","shape":{"box":[[0,"h"],[0,1]]},
        "dofs":[{"name":"x","type":"translate","axis":"x","range":[-9,"h"]}]}]})";
    EXPECT_ERROR(dofRange, "nomads[0].dofs[0].range[1]", "expected a number, got \"h\"");
}

TEST(DesignParameters, FixingAnUnknownOrOutOfRangeParameterIsRefused) {
    const Scene s = parseScene(wallScene("\"h\"", kHeight), "t.json");
    EXPECT_THROW(designAt(s, {{"q", 0.0}}), SceneError);
    EXPECT_THROW(designAt(s, {{"h", 5.0}}), SceneError);
}

// Closed form: the nomad [-0.5, 0.5]² at (x, y) meets the wall [-1, 1] × [-9, h] iff
// |x| < 1.5 and y < h + 0.5; it touches at y = h + 0.5.
TEST(DesignParameters, AnalyticMapHasTheClosedFormThresholdInTheParameter) {
    const Scene s = parseScene(wallScene("\"h\"", kHeight), "t.json");
    const PreciseMap map = PreciseMap::build(s);
    ASSERT_EQ(map.dofCount(), 3u);
    for (double h : {-1.7, -0.25, 0.5, 1.3, 2.0}) {
        EXPECT_EQ(classifyAt(map, {0.3, h + 0.5, h}), Classification::Contact) << h;
        EXPECT_EQ(classifyAt(map, {0.3, h + 0.49, h}), Classification::Prohibited) << h;
        EXPECT_EQ(classifyAt(map, {0.3, h + 0.51, h}), Classification::Safe) << h;
        EXPECT_EQ(classifyAt(map, {1.6, h - 1, h}), Classification::Safe) << h;
    }
    // For which heights does the configuration (0, 1) collide? Those above 0.5, and only those.
    EXPECT_EQ(classifyAt(map, {0, 1, 0.45}), Classification::Safe);
    EXPECT_EQ(classifyAt(map, {0, 1, 0.5}), Classification::Contact);
    EXPECT_EQ(classifyAt(map, {0, 1, 0.55}), Classification::Prohibited);
}

// A parameter in a moving body and a parameter in an obstacle at once, both through
// expressions of two parameters: the nomad is the box [-a/2, a/2]², the wall's top is
// h - a/2. Contact at y = h, any a.
TEST(DesignParameters, TwoParametersInBodyAndObstacleKeepTheClosedForm) {
    const std::string text =
        R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "parameters":[{"name":"h","range":[-2,2],"value":0},{"name":"a","range":[0.5,2],"value":1}],
      "obstacles":[{"name":"wall","shape":{"box":[[-1,1],[-9,"h - a/2"]]}}],
      "nomads":[{"name":"n","shape":{"box":[["-a/2","a/2"],["-0.5*a","0.5*a"]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-8,9]}],"initial":{"x":-5}}]})";
    const Scene s = parseScene(text, "t.json");
    const PreciseMap map = PreciseMap::build(s);
    for (double h : {-1.5, 0.0, 1.0})
        for (double a : {0.5, 1.2, 2.0}) {
            EXPECT_EQ(classifyAt(map, {0, h, h, a}), Classification::Contact) << h << " " << a;
            EXPECT_EQ(classifyAt(map, {0, h - 0.01, h, a}), Classification::Prohibited);
            EXPECT_EQ(classifyAt(map, {0, h + 0.01, h, a}), Classification::Safe);
            // Sideways: the wall's side x = 1 meets the nomad's at x = 1 + a/2.
            EXPECT_EQ(classifyAt(map, {1 + a / 2, h - 1, h, a}), Classification::Contact);
            EXPECT_EQ(classifyAt(map, {1 + a / 2 + 0.01, h - 1, h, a}), Classification::Safe);
        }
}

TEST(DesignParameters, TurningFacesAreRefusedByTheAnalyticMapmaker) {
    // The hull's slanted edge turns as h moves its apex: the terms would not be affine in h.
    const std::string text = R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},)" + kHeight + R"(
      "obstacles":[{"name":"ramp","shape":{"hull":[[0,0],[3,0],[0,"3 + h"]]}}],
      "nomads":[{"name":"n","shape":{"box":[[-0.5,0.5],[-0.5,0.5]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]}],"initial":{"x":-5}}]})";
    const Scene s = parseScene(text, "t.json");
    try {
        PreciseMap::build(s);
        FAIL() << "no error";
    } catch (const PreciseMapError& e) {
        EXPECT_NE(std::string(e.what()).find("obstacle 'ramp'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("param.h"), std::string::npos) << e.what();
    }
}

TEST(DesignParameters, GroundTruthPosesTheConcreteDesign) {
    const Scene s = parseScene(wallScene("\"h\"", kHeight), "t.json");
    const InterferenceChecker checker(s);
    EXPECT_EQ(checker.classify(Configuration{{0, 1, 0.45}}), Classification::Safe);
    EXPECT_EQ(checker.classify(Configuration{{0, 1, 0.55}}), Classification::Prohibited);
    EXPECT_EQ(checker.classify(Configuration{{0, 1, 0.5}}), Classification::Contact);
}

// For several fixed designs the parameterised map answers what the map of the concrete design
// (designAt, a scene without parameters) answers, on 10^5 random configurations each; both
// agree with the FCL route. On the two resource scenes with a design parameter, and a 3-D test
// scene whose turning peg meets the slot edge to edge (Type C terms over the parameter).
class DesignAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(DesignAgreement, ParameterisedMapEqualsConcreteDesignsAndGroundTruth) {
    const std::filesystem::path file =
        GetParam().starts_with("tests/") ? std::filesystem::path(ORIENTEER_SOURCE_DIR) / GetParam()
                                         : kScenes / GetParam();
    const Scene family = loadScene(file.string());
    ASSERT_EQ(family.parameters.size(), 1u);
    const PreciseMap familyMap = PreciseMap::build(family);
    const Parameter& par = family.parameters.front();
    const std::size_t n = orienteer::test::sampleBudget(100000), d = family.firstParameter();
    std::mt19937_64 rng(918273);
    for (double t : {0.0, 0.37, 0.81, 1.0}) {
        const double value = par.lo + t * (par.hi - par.lo);
        const Scene design = designAt(family, {{par.name, value}});
        ASSERT_EQ(design.dofs.size(), d);
        const PreciseMap designMap = PreciseMap::build(design);
        std::vector<double> flat(n * d), flatFamily(n * (d + 1));
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = 0; k < d; ++k) {
                const Dof& dof = design.dofs[k];
                flat[i * d + k] = flatFamily[i * (d + 1) + k] =
                    std::uniform_real_distribution<double>(dof.lo, dof.hi)(rng);
            }
            flatFamily[i * (d + 1) + d] = value;
        }
        std::vector<Classification> a(n), b(n);
        designMap.classifyBatch(flat, a);
        familyMap.classifyBatch(flatFamily, b);
        std::size_t same = 0, prohibited = 0;
        for (std::size_t i = 0; i < n; ++i) {
            same += a[i] == b[i];
            prohibited += a[i] == Classification::Prohibited;
        }
        EXPECT_EQ(same, n) << par.name << "=" << value;
        EXPECT_GT(prohibited, n / 20) << "a test that cannot fail: too few collisions";
        EXPECT_LT(prohibited, n - n / 20);

        ValidationOptions o;
        o.samples = orienteer::test::sampleBudget(5000);
        const ValidationReport r = validateMap(design, designMap, InterferenceChecker(design), o);
        EXPECT_TRUE(r.valid()) << par.name << "=" << value << ": " << r.wrong() << " wrong";
    }
    // The family map against the checker of the family (16 random designs).
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(20000);
    const ValidationReport r = validateMap(family, familyMap, InterferenceChecker(family), o);
    EXPECT_TRUE(r.valid()) << r.wrong() << " wrong";
    EXPECT_EQ(r.agree + r.withinBand, r.samples);
}

INSTANTIATE_TEST_SUITE_P(Resources, DesignAgreement,
                         ::testing::Values("snap_fit_2d.json", "housing_catch_lip_2d.json",
                                           "tests/data/design/turning_peg_slot_3d.json"),
                         [](const auto& info) {
                             std::string s = info.param;
                             s = s.substr(s.rfind('/') + 1);
                             return s.substr(0, s.find('.'));
                         });
