// StudentPair, as the page's JS sees it (embind): web/site/editor.js is the only caller.

#include "InPageCheck.h"
#include "Lab.h"
#include "StudentPair.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

namespace {

using llum::web::StudentPair;

// The last draw's RGBA8 bytes, a view into the module's memory (valid until the next draw).
emscripten::val pixels(const StudentPair& pair) {
    const auto& p = pair.image().pixels;
    return emscripten::val(emscripten::typed_memory_view(p.size(), p.data()));
}

// The reading's notes as one text, a line each.
std::string readingNotes(const StudentPair& pair) {
    std::string text;
    for (const std::string& n : pair.readingNotes())
        text += (text.empty() ? "" : "\n") + n;
    return text;
}

int width(const StudentPair& pair) {
    return pair.image().width;
}

int height(const StudentPair& pair) {
    return pair.image().height;
}

} // namespace

EMSCRIPTEN_BINDINGS(llum_student) {
    emscripten::function("checkPair", &llum::web::checkPair);
    emscripten::class_<StudentPair>("StudentPair")
        .constructor<>()
        .function("compile", &StudentPair::compile)
        .function("compiled", &StudentPair::compiled)
        .function("draw", &StudentPair::draw)
        .function("heatMapMax", &StudentPair::heatMapMax)
        .function("referenceShading", &StudentPair::referenceShading)
        .function("pairMs", &StudentPair::pairMs)
        .function("trialMs", &StudentPair::trialMs)
        .function("predictedMs", &StudentPair::predictedMs)
        .function("trace", &StudentPair::trace)
        .function("stage", &StudentPair::stage)
        .function("readingNotes", &readingNotes)
        .function("traceMs", &StudentPair::traceMs)
        .function("loseContext", &StudentPair::loseContext)
        .function("deviceName", &StudentPair::deviceName)
        .function("pixels", &pixels)
        .function("width", &width)
        .function("height", &height);
}
