// Lab, as the page's JS sees it (embind): web/site/page.js is the only caller.

#include "Lab.h"

#include "llum/core/Messages.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <nlohmann/json.hpp>

namespace {

using llum::web::Lab;

// The last render's RGBA8 bytes, a view into the module's memory (valid until the next render).
emscripten::val pixels(const Lab& lab) {
    const auto& p = lab.image().pixels;
    return emscripten::val(emscripten::typed_memory_view(p.size(), p.data()));
}

int width(const Lab& lab) {
    return lab.image().width;
}

int height(const Lab& lab) {
    return lab.image().height;
}

// llum's message catalogue (llum/core/Messages.h) in `language` ("en", "ca" or "es"; English for
// any other), as a JSON object of id to text: the page's every word, the same catalogue that
// `llum view --lang` and `llum check --lang` read.
std::string messages(const std::string& language) {
    const llum::Language l = llum::parseLanguage(language).value_or(llum::Language::English);
    nlohmann::json out = nlohmann::json::object();
    for (const std::string& id : llum::messageIds())
        out[id] = llum::messageText(id, l);
    return out.dump();
}

} // namespace

EMSCRIPTEN_BINDINGS(llum) {
    emscripten::function("messages", &messages);
    emscripten::register_vector<float>("FloatVector");
    emscripten::class_<Lab>("Lab")
        .constructor<>()
        .class_function("sceneNames", &Lab::sceneNames)
        .function("loadNamed", &Lab::loadNamed)
        .function("loadFile", &Lab::loadFile)
        .function("run", &Lab::run)
        .function("controls", &Lab::controls)
        .function("setShading", &Lab::setShading)
        .function("setSize", &Lab::setSize)
        .function("setNormals", &Lab::setNormals)
        .function("setWeighting", &Lab::setWeighting)
        .function("setSubdivisions", &Lab::setSubdivisions)
        .function("setLightPosition", &Lab::setLightPosition)
        .function("dragLight", &Lab::dragLight)
        .function("viewLabels", &Lab::viewLabels)
        .function("heatMapMax", &Lab::heatMapMax)
        .function("setRenderer", &Lab::setRenderer)
        .function("loseGpu", &Lab::loseGpu)
        .function("renderer", &Lab::renderer)
        .function("lastRenderer", &Lab::lastRenderer)
        .function("renderNote", &Lab::renderNote)
        .function("deviceName", &Lab::deviceName)
        .function("render", &Lab::render)
        .function("renderError", &Lab::renderError)
        .function("pixels", &pixels)
        .function("width", &width)
        .function("height", &height)
        .function("explain", &Lab::explain)
        .function("vectors", &Lab::vectors)
        .function("sceneJson", &Lab::sceneJson)
        .function("notes", &Lab::notes);
}
