// Where the camera looks from (`--view`, `--up`): a model's up axis from its format's
// convention and its shape, and the camera put around its target at given angles.
#include "llum/scene/ViewChoice.h"

#include "llum/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace llum {

namespace {

std::string lowerExtension(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Assimp's 3DS importer turns the whole scene -90 degrees about X (3ds Max is Z-up, Assimp's
// space Y-up); llum's own readers keep the file's axes.
bool turnedByImporter(const std::filesystem::path& model) {
    return lowerExtension(model) == ".3ds";
}

} // namespace

ViewAngles parseViewAngles(const std::string& text) {
    std::vector<float> values;
    const char* p = text.c_str();
    bool dangling = false; // a comma with no number after it
    while (true) {
        char* end = nullptr;
        const float v = std::strtof(p, &end);
        if (end == p || !std::isfinite(v))
            break;
        values.push_back(v);
        dangling = false;
        p = end;
        if (*p != ',')
            break;
        ++p;
        dangling = true;
    }
    const bool complete = !dangling && *p == '\0' && (values.size() == 2 || values.size() == 3);
    if (!complete)
        throw UsageError("--view: expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, "
                         "scene units), got \"" +
                         text + "\"");
    if (std::abs(values[1]) >= 90.0f)
        throw UsageError("--view: the elevation must lie between -90 and 90 degrees (not "
                         "included), got " +
                         text);
    ViewAngles v{values[0], values[1], std::nullopt};
    if (values.size() == 3) {
        if (!(values[2] > 0.0f))
            throw UsageError("--view: the distance must be above 0, got " + text);
        v.distance = values[2];
    }
    return v;
}

UpAxis parseUpAxis(const std::string& text) {
    if (text == "x")
        return UpAxis::X;
    if (text == "y")
        return UpAxis::Y;
    if (text == "z")
        return UpAxis::Z;
    if (text == "auto")
        return UpAxis::Auto;
    throw UsageError("--up: expected x, y, z or auto, got \"" + text + "\"");
}

const char* toString(UpAxis axis) {
    switch (axis) {
    case UpAxis::X:
        return "x";
    case UpAxis::Y:
        return "y";
    case UpAxis::Z:
        return "z";
    case UpAxis::Auto:
        break;
    }
    return "auto";
}

UpAxis formatUpAxis(const std::filesystem::path& model) {
    const std::string ext = lowerExtension(model);
    return ext == ".3ds" || ext == ".blend" || ext == ".stl" ? UpAxis::Z : UpAxis::Y;
}

UpAxis autoUpAxis(const std::filesystem::path& model, const glm::vec3& extent) {
    const UpAxis format = formatUpAxis(model);
    const float along = format == UpAxis::Z ? extent.z : extent.y;
    const float other = format == UpAxis::Z ? extent.y : extent.z;
    const bool shortest = along <= extent.x && along <= other;
    if (shortest && other > 1.05f * along)
        return format == UpAxis::Z ? UpAxis::Y : UpAxis::Z;
    return format;
}

glm::vec3 meshDirection(const std::filesystem::path& model, const glm::vec3& d) {
    return turnedByImporter(model) ? glm::vec3(d.x, d.z, -d.y) : d;
}

glm::vec3 fileDirection(const std::filesystem::path& model, const glm::vec3& d) {
    return turnedByImporter(model) ? glm::vec3(d.x, -d.z, d.y) : d;
}

glm::vec3 axisVector(UpAxis axis) {
    switch (axis) {
    case UpAxis::X:
        return {1.0f, 0.0f, 0.0f};
    case UpAxis::Z:
        return {0.0f, 0.0f, 1.0f};
    case UpAxis::Y:
    case UpAxis::Auto:
        break;
    }
    return {0.0f, 1.0f, 0.0f};
}

glm::vec3 frontFor(UpAxis axis) {
    return axis == UpAxis::Z ? glm::vec3(0.0f, -1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
}

void placeCamera(Camera& camera, const glm::vec3& up, const glm::vec3& front,
                 const ViewAngles& angles) {
    const glm::dvec3 u = glm::normalize(glm::dvec3(up));
    glm::dvec3 f = glm::dvec3(front) - glm::dot(glm::dvec3(front), u) * u;
    if (glm::length(f) < 1e-9) // a front along up: any direction across it
        f = std::abs(u.z) < 0.9 ? glm::dvec3(0, 0, 1) - u.z * u : glm::dvec3(0, -1, 0) - u.y * u;
    f = glm::normalize(f);
    const glm::dvec3 r = glm::cross(u, f);
    const double az = glm::radians(double(angles.azimuth)),
                 el = glm::radians(double(angles.elevation));
    const glm::dvec3 dir = std::cos(el) * (std::cos(az) * f + std::sin(az) * r) + std::sin(el) * u;
    const double current = glm::length(glm::dvec3(camera.eye) - glm::dvec3(camera.target));
    const double distance = angles.distance ? double(*angles.distance) : current;
    if (current > 0.0 && distance != current) {
        camera.near = float(double(camera.near) * distance / current);
        camera.far = float(double(camera.far) * distance / current);
    }
    camera.eye = glm::vec3(glm::dvec3(camera.target) + dir * distance);
    camera.up = glm::vec3(u);
}

} // namespace llum
