// llum check on the mistakes seen in real coursework, each written here the way students of
// the course write it (tests/data/check/): each must fail with its own id.
#include "CheckTestUtil.h"
#include "check/CheckInternal.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace llum::check;
using namespace llum::check::test;

namespace {

// `nothingElse`: the report names the place and the mistake and no other diagnosis.
void expectMistake(const std::string& name, const std::string& where, const std::string& id,
                   bool nothingElse = false) {
    SCOPED_TRACE(name);
    const CheckReport r = checkCase(name);
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_FALSE(r.passed) << formatText(r);
    EXPECT_STREQ(verdict(r), "fail");
    const std::vector<std::string> got = ids(r);
    ASSERT_GE(got.size(), 2u) << formatText(r);
    EXPECT_EQ(got[0], where) << formatText(r);
    EXPECT_EQ(got[1], id) << formatText(r);
    EXPECT_EQ(diagnosis(r, "wrong-formula"), nullptr) << formatText(r);
    if (nothingElse)
        EXPECT_EQ(got, (std::vector<std::string>{where, id})) << formatText(r);
}

} // namespace

TEST(CheckMistakes, NormalisedInTheVertexShaderOnly) {
    // NSCO = normalize(NormalMatrix * normal) in the VS, used as it comes in the FS.
    expectMistake("vs-normalize-only", "per-fragment", "normal-not-renormalized");
}

TEST(CheckMistakes, LightMultipliedByTheModelTransform) {
    expectMistake("light-times-model", "per-fragment", "light-times-model");
}

TEST(CheckMistakes, LightMultipliedByTheModelTransformAlone) {
    // focusSCO = TG * vec4(posFocus, 1.0): neither light-times-model (view * TG) nor a light
    // left in SCA, which differ from it only where TG is not the identity.
    expectMistake("light-times-model-only", "per-fragment", "light-times-model-only",
                  /*nothingElse=*/true);
}

TEST(CheckMistakes, ViewVectorFromTheModelSpaceVertex) {
    // Per vertex, Especular() takes V = normalize(-vertex), the attribute in model space.
    expectMistake("v-model-vertex", "per-vertex", "view-from-model-vertex");
}

TEST(CheckMistakes, SpecularNotLitByTheLightColour) {
    expectMistake("specular-white", "per-fragment", "specular-other-colour");
}

TEST(CheckMistakes, LightDirectionInterpolatedFromTheVertices) {
    expectMistake("light-interpolated", "per-fragment", "light-interpolated");
}

TEST(CheckMistakes, LambertPlusPhongCountsAmbientAndDiffuseTwice) {
    expectMistake("lambert-plus-phong", "per-fragment", "ambient-diffuse-twice");
}

TEST(CheckMistakes, TwoMistakesAreBothNamed) {
    // posFocus used without view, and N normalised in the VS only.
    const CheckReport r = checkCase("two-mistakes");
    EXPECT_STREQ(verdict(r), "fail");
    EXPECT_EQ(ids(r).front(), "per-fragment") << formatText(r);
    for (const char* id : {"light-not-in-eye-space", "normal-not-renormalized"}) {
        const Diagnosis* d = diagnosis(r, id);
        ASSERT_NE(d, nullptr) << id << "\n" << formatText(r);
        EXPECT_GT(d->confidence, 0.2) << id << "\n" << formatText(r);
    }
}

TEST(CheckMistakes, ThreeMistakesAreAllNamed) {
    // No N.L gate, pow(x, 0) = 1 for shininess 0 (no fmatshin == 0 test), N normalised in the
    // VS only.
    const CheckReport r = checkCase("three-mistakes");
    EXPECT_STREQ(verdict(r), "fail");
    for (const char* id : {"specular-without-gate", "wrong-formula", "normal-not-renormalized"})
        EXPECT_NE(diagnosis(r, id), nullptr) << id << "\n" << formatText(r);
}

TEST(CheckMistakes, AMistakeCombinationNoFixedVariantHasIsFoundByPeeling) {
    // posFocus without view, and N normalised nowhere (neither in the VS nor in the FS): no
    // variant of the first round has both (makeVariants' combinations pair the light with the
    // VS-only normalisation); the peeling search adds the second mistake to the nearest ones.
    const std::vector<Variant> first = makeVariants(1);
    EXPECT_TRUE(std::none_of(first.begin(), first.end(), [](const Variant& v) {
        return v.define.find("MUT_LIGHT_EYE") != std::string::npos &&
               v.define.find("MUT_NO_RENORMALIZE") != std::string::npos;
    }));
    const CheckReport r = checkCase("never-normalized-light-not-in-eye-space");
    EXPECT_STREQ(verdict(r), "fail");
    EXPECT_EQ(ids(r), (std::vector<std::string>{"per-fragment", "light-not-in-eye-space",
                                                "normal-not-renormalized"}))
        << formatText(r);
    EXPECT_NE(r.nearestVariant.find("MUT_NO_RENORMALIZE"), std::string::npos) << r.nearestVariant;
    for (const Diagnosis& d : r.diagnoses)
        EXPECT_GT(d.confidence, 0.5) << d.id << "\n" << formatText(r);
}
