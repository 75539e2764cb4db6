#pragma once

// The names of llum's small vocabularies, one table each, as scene files, the command line,
// the viewer's script and panel and the page spell them: parse, format and the nearest name
// to a misspelt one.
#include "llum/core/Camera.h"
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace llum {

template <class E> struct Named {
    std::string_view name;
    E value;
};

/// One table per vocabulary, in the enum's order (the panel's radio buttons follow it).
template <class E> struct Vocabulary;
template <> struct Vocabulary<Shading> {
    static constexpr Named<Shading> names[] = {{"none", Shading::None},
                                               {"flat", Shading::Flat},
                                               {"gouraud", Shading::Gouraud},
                                               {"phong", Shading::Phong}};
};
template <> struct Vocabulary<NormalsMode> {
    static constexpr Named<NormalsMode> names[] = {
        {"vertex", NormalsMode::Vertex}, {"face", NormalsMode::Face}, {"file", NormalsMode::File}};
};
template <> struct Vocabulary<Weighting> {
    static constexpr Named<Weighting> names[] = {
        {"uniform", Weighting::Uniform}, {"area", Weighting::Area}, {"angle", Weighting::Angle}};
};
template <> struct Vocabulary<Space> {
    static constexpr Named<Space> names[] = {{"world", Space::World}, {"eye", Space::Eye}};
};
template <> struct Vocabulary<SpecularModel> {
    static constexpr Named<SpecularModel> names[] = {{"phong", SpecularModel::Phong},
                                                     {"blinn", SpecularModel::Blinn}};
};
template <> struct Vocabulary<ProvokingVertex> {
    static constexpr Named<ProvokingVertex> names[] = {{"last", ProvokingVertex::Last},
                                                       {"first", ProvokingVertex::First}};
};
template <> struct Vocabulary<FlatNormal> {
    static constexpr Named<FlatNormal> names[] = {{"face", FlatNormal::Face},
                                                  {"provoking", FlatNormal::Provoking}};
};
template <> struct Vocabulary<Projection> {
    static constexpr Named<Projection> names[] = {{"perspective", Projection::Perspective},
                                                  {"orthographic", Projection::Orthographic}};
};
template <> struct Vocabulary<Primitive> {
    static constexpr Named<Primitive> names[] = {
        {"quad", Primitive::Quad},     {"cube", Primitive::Cube},
        {"sphere", Primitive::Sphere}, {"icosphere", Primitive::Icosphere},
        {"torus", Primitive::Torus},   {"teapot", Primitive::Teapot}};
};
template <> struct Vocabulary<Interpolation> {
    static constexpr Named<Interpolation> names[] = {
        {"perspective", Interpolation::PerspectiveCorrect}, {"affine", Interpolation::Affine}};
};
template <> struct Vocabulary<Backend> {
    static constexpr Named<Backend> names[] = {{"gl", Backend::Gl}, {"cpu", Backend::Cpu}};
};

template <class E> constexpr std::span<const Named<E>> namesOf() {
    return Vocabulary<E>::names;
}

/// The value's name ("gouraud").
template <class E> constexpr std::string_view format(E value) {
    for (const Named<E>& n : namesOf<E>())
        if (n.value == value)
            return n.name;
    return "?";
}

/// The value called `name`, if one is.
template <class E> constexpr std::optional<E> parse(std::string_view name) {
    for (const Named<E>& n : namesOf<E>())
        if (n.name == name)
            return n.value;
    return std::nullopt;
}

/// Every name, in the table's order (a command line's choices).
template <class E> std::vector<std::string> nameList() {
    std::vector<std::string> out;
    for (const Named<E>& n : namesOf<E>())
        out.emplace_back(n.name);
    return out;
}

/// The names joined by ", " (an error's "valid: ...").
template <class E> std::string joinedNames() {
    std::string out;
    for (const Named<E>& n : namesOf<E>())
        out += (out.empty() ? "" : ", ") + std::string(n.name);
    return out;
}

/// The edits (insert, delete, replace, swap two neighbours) from a to b.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The name of `names` nearest to `typed` when `typed` is a near miss of it: fewer than 3
/// edits, and no more than half of the name's letters (rounded down; 1 for a name of one
/// letter); the first of equals wins. Empty when none is that near.
std::string_view closest(std::string_view typed, std::span<const std::string_view> names);

/// The same over a vocabulary.
template <class E> std::string_view closest(std::string_view typed) {
    std::vector<std::string_view> names;
    for (const Named<E>& n : namesOf<E>())
        names.push_back(n.name);
    return closest(typed, names);
}

} // namespace llum
