// llum/core/Names.h: one name table per vocabulary, and the edit distance behind "did you mean".
#include "llum/core/Names.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace llum;

namespace {

// Each value's name as SPEC's scene format spells it (docs/scene-format.md), by hand.
template <class E> void expectNames(const std::vector<std::pair<std::string, E>>& expected) {
    ASSERT_EQ(namesOf<E>().size(), expected.size());
    std::size_t i = 0;
    for (const auto& [name, value] : expected) {
        EXPECT_EQ(std::string(format(value)), name);
        ASSERT_TRUE(parse<E>(name).has_value()) << name;
        EXPECT_EQ(*parse<E>(name), value) << name;
        EXPECT_EQ(std::string(namesOf<E>()[i].name), name) << "table order";
        ++i;
    }
}

} // namespace

TEST(Names, EveryVocabularyFormatsAndParsesItsNames) {
    expectNames<Shading>({{"none", Shading::None},
                          {"flat", Shading::Flat},
                          {"gouraud", Shading::Gouraud},
                          {"phong", Shading::Phong}});
    expectNames<NormalsMode>({{"vertex", NormalsMode::Vertex},
                              {"face", NormalsMode::Face},
                              {"file", NormalsMode::File}});
    expectNames<Weighting>(
        {{"uniform", Weighting::Uniform}, {"area", Weighting::Area}, {"angle", Weighting::Angle}});
    expectNames<Space>({{"world", Space::World}, {"eye", Space::Eye}});
    expectNames<SpecularModel>({{"phong", SpecularModel::Phong}, {"blinn", SpecularModel::Blinn}});
    expectNames<ProvokingVertex>(
        {{"last", ProvokingVertex::Last}, {"first", ProvokingVertex::First}});
    expectNames<Projection>(
        {{"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}});
    expectNames<Primitive>({{"quad", Primitive::Quad},
                            {"cube", Primitive::Cube},
                            {"sphere", Primitive::Sphere},
                            {"icosphere", Primitive::Icosphere},
                            {"torus", Primitive::Torus},
                            {"teapot", Primitive::Teapot}});
    expectNames<Interpolation>(
        {{"perspective", Interpolation::PerspectiveCorrect}, {"affine", Interpolation::Affine}});
    expectNames<Backend>({{"gl", Backend::Gl}, {"cpu", Backend::Cpu}});
}

TEST(Names, ANameOfNoVocabularyParsesToNothing) {
    EXPECT_FALSE(parse<Shading>("Phong").has_value()); // names are lower case, exactly
    EXPECT_FALSE(parse<Shading>("").has_value());
    EXPECT_FALSE(parse<Space>("sco").has_value());
    EXPECT_FALSE(parse<Primitive>("cube ").has_value());
}

TEST(Names, TheListsAreTheTablesInOrder) {
    EXPECT_EQ(joinedNames<Shading>(), "none, flat, gouraud, phong");
    EXPECT_EQ(nameList<Backend>(), (std::vector<std::string>{"gl", "cpu"}));
    // The primitives' table (Primitives.h) takes its names from here.
    EXPECT_EQ(primitiveNames(), "quad, cube, sphere, icosphere, torus, teapot");
    for (const PrimitiveInfo& info : primitives())
        EXPECT_EQ(info.name, format(info.primitive));
    // Scene.h's own pair, kept for its callers.
    EXPECT_STREQ(toString(Shading::Gouraud), "gouraud");
    EXPECT_EQ(parseShading("flat"), Shading::Flat);
}

TEST(Names, EditDistanceCountsInsertionsDeletionsReplacementsAndSwaps) {
    // By hand: kitten -> sitten -> sittin -> sitting.
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("render", "render"), 0u);
    EXPECT_EQ(editDistance("redner", "render"), 1u); // one swap of neighbours, not two edits
    EXPECT_EQ(editDistance("ab", "ba"), 1u);
    EXPECT_EQ(editDistance("abc", "ca"), 3u); // a swap is of neighbours, edited no further
    EXPECT_EQ(editDistance("lights", "light"), 1u);
}

TEST(Names, ClosestSuggestsOnlyNearMisses) {
    EXPECT_EQ(closest<Shading>("gouruad"), "gouraud");
    EXPECT_EQ(closest<Shading>("phnog"), "phong");
    EXPECT_EQ(closest<Primitive>("sphre"), "sphere");
    EXPECT_EQ(closest<Shading>("xyz"), "");
    // Three edits are too many, whatever the length.
    EXPECT_EQ(closest<Primitive>("icsfre"), "");
    // A short name takes at most half its letters: "gl" from "xl" (1 of 2), not from "xy".
    EXPECT_EQ(closest<Backend>("xl"), "gl");
    EXPECT_EQ(closest<Backend>("xy"), "");
    // The first of equals wins: "fla" is one edit from "flat" only; "eye" and "eye" exact.
    EXPECT_EQ(closest<Shading>("fla"), "flat");
    EXPECT_EQ(closest<Space>("eye"), "eye");
}
