// The trace as text (the student's source with the values under each executed line) and as
// JSON.
#include "CheckInternal.h"

#include "llum/check/Trace.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace llum::check {

std::vector<std::string> sourceLines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l))
        out.push_back(l);
    return out;
}

namespace {

std::string number(float v) {
    if (std::isnan(v))
        return "?";
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", double(v));
    return b;
}

std::string valueText(const TracedValue& v) {
    if (v.components.size() == 1)
        return number(v.components[0]);
    std::string s = "(";
    for (std::size_t i = 0; i < v.components.size(); ++i)
        s += (i ? ", " : "") + number(v.components[i]);
    return s + ")";
}

// The values by line, in execution order.
std::map<int, std::vector<const TracedValue*>> byLine(const StageTrace& s) {
    std::map<int, std::vector<const TracedValue*>> out;
    for (const TracedValue& v : s.values)
        out[v.line].push_back(&v);
    return out;
}

void stageText(std::ostringstream& o, const StageTrace& s, const std::string& text,
               const std::string& file, const TracedValue* departure) {
    const auto values = byLine(s);
    std::map<int, bool> notReached;
    for (int st : s.notReached)
        notReached[s.reading.statements[std::size_t(st)].line] = true;
    const std::vector<std::string> src = sourceLines(text);
    for (std::size_t i = 0; i < src.size(); ++i) {
        const int line = int(i) + 1;
        char head[32];
        std::snprintf(head, sizeof head, "%5d | ", line);
        o << head << src[i] << "\n";
        if (const auto it = values.find(line); it != values.end()) {
            for (const TracedValue* v : it->second) {
                o << (v == departure ? "  >>> | " : "      | ") << "  " << v->name;
                if (v->iteration > 0)
                    o << " [" << v->iteration << "]";
                o << " = " << valueText(*v);
                if (!v->matches.empty())
                    o << "   = " << v->matches;
                else if (!v->mistake.empty())
                    o << "   = " << v->mistakeText << " [" << v->mistake << "]";
                if (v == departure)
                    o << "   <- the first value that leaves the reference (" << file << ":" << line
                      << ")";
                o << "\n";
            }
        } else if (notReached.count(line)) {
            o << "      |   (not reached)\n";
        }
    }
    for (const std::string& n : s.notes)
        o << "  note: " << n << "\n";
}

const TracedValue* departureOf(const PixelTrace& t, const StageTrace& s, const char* stage) {
    if (t.departure < 0 || t.departureStage != stage || std::size_t(t.departure) >= s.values.size())
        return nullptr;
    return &s.values[std::size_t(t.departure)];
}

nlohmann::json valuesJson(const StageTrace& s) {
    nlohmann::json a = nlohmann::json::array();
    for (const TracedValue& v : s.values) {
        nlohmann::json j{{"line", v.line},
                         {"name", v.name},
                         {"type", v.type},
                         {"iteration", v.iteration},
                         {"input", v.statement < 0}};
        nlohmann::json c = nlohmann::json::array();
        for (float f : v.components)
            c.push_back(std::isnan(f) ? nlohmann::json(nullptr) : nlohmann::json(f));
        j["value"] = c;
        if (!v.matches.empty()) {
            j["matches"] = v.matches;
            j["match_error"] = v.matchError;
        }
        if (!v.mistake.empty())
            j["mistake"] = {{"id", v.mistake}, {"text", v.mistakeText}};
        a.push_back(j);
    }
    return a;
}

} // namespace

std::string traceText(const PixelTrace& t, const ShaderPair& pair) {
    std::ostringstream o;
    o << "trace of pixel " << t.x << "," << t.y << " (row 0 at the top)";
    if (!t.covered) {
        o << ": no fragment of the program there (the background)\n";
        return o.str();
    }
    o << ": object " << t.object << ", triangle " << t.triangle << " (vertices " << t.vertices[0]
      << ", " << t.vertices[1] << ", " << t.vertices[2] << ")\n\n";
    o << "fragment stage, " << pair.fragmentName << ", at the fragment that won the pixel:\n";
    stageText(o, t.fragment, pair.fragmentText, "frag", departureOf(t, t.fragment, "fragment"));
    for (int k = 0; k < 3; ++k) {
        o << "\nvertex stage, " << pair.vertexName << ", at vertex " << t.vertices[std::size_t(k)]
          << " (corner " << k << " of the triangle):\n";
        stageText(o, t.vertex[std::size_t(k)], pair.vertexText, "vert",
                  k == 0 ? departureOf(t, t.vertex[0], "vertex") : nullptr);
    }
    o << "\n";
    std::string traced = "(";
    for (int c = 0; c < t.outputComponents; ++c)
        traced += (c ? ", " : "") + number(t.traced[c]);
    traced += ")";
    if (t.matches)
        o << "the traced colour " << traced
          << " matches the drawn pixel: bit for bit in float, byte for byte in the image ("
          << int(t.drawnBytes[0]) << ", " << int(t.drawnBytes[1]) << ", " << int(t.drawnBytes[2])
          << ")\n";
    else
        o << "the traced colour does NOT match the drawn pixel:" << t.mismatch << "\n";
    o << "the reference's colour there: (" << number(t.reference.r) << ", " << number(t.reference.g)
      << ", " << number(t.reference.b) << ")\n";
    return o.str();
}

std::string traceJson(const PixelTrace& t, const ShaderPair& pair) {
    nlohmann::json j{{"pixel", {t.x, t.y}}, {"covered", t.covered}};
    if (t.covered) {
        j["object"] = t.object;
        j["triangle"] = t.triangle;
        j["vertices"] = {t.vertices[0], t.vertices[1], t.vertices[2]};
        j["fragment"] = {{"file", pair.fragmentName},
                         {"values", valuesJson(t.fragment)},
                         {"notes", t.fragment.notes}};
        nlohmann::json vs = nlohmann::json::array();
        for (const StageTrace& s : t.vertex)
            vs.push_back({{"file", pair.vertexName}, {"values", valuesJson(s)}});
        j["vertex"] = vs;
        std::vector<float> traced, drawn;
        for (int c = 0; c < t.outputComponents; ++c) {
            traced.push_back(t.traced[c]);
            drawn.push_back(t.drawn[c]);
        }
        j["traced_colour"] = traced;
        j["drawn_colour"] = drawn;
        j["reference_colour"] = {t.reference.r, t.reference.g, t.reference.b};
        if (t.departure >= 0) {
            const StageTrace& s = t.departureStage == "vertex" ? t.vertex[0] : t.fragment;
            const TracedValue& v = s.values[std::size_t(t.departure)];
            j["departure"] = {{"file", t.departureStage}, {"line", v.line}, {"name", v.name}};
        }
    }
    j["drawn_bytes"] = {t.drawnBytes[0], t.drawnBytes[1], t.drawnBytes[2], t.drawnBytes[3]};
    j["matches_drawn_pixel"] = t.matches;
    if (!t.matches)
        j["mismatch"] = t.mismatch;
    j["seconds"] = t.seconds;
    return j.dump(2);
}

} // namespace llum::check
