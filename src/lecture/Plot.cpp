#include "llum/lecture/Plot.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Composite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <vector>

namespace llum::lecture {

namespace {

constexpr int LEFT = 70, RIGHT = 160, TOP = 36, BOTTOM = 50;

std::string number(double v) {
    char buf[32];
    if (std::abs(v) >= 1e6)
        std::snprintf(buf, sizeof buf, "%.0fM", v / 1e6);
    else if (std::abs(v) >= 1e3)
        std::snprintf(buf, sizeof buf, "%.0fk", v / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string hex(glm::vec3 c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(255 * c.r)),
                  int(std::lround(255 * c.g)), int(std::lround(255 * c.b)));
    return buf;
}

// A round step for about `count` ticks over `range`: 1, 2 or 5 times a power of ten.
double roundStep(double range, int count) {
    const double raw = range / count;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * p >= raw)
            return m * p;
    return 10.0 * p;
}

// Data to plot space: x and y in [0, 1].
struct Mapping {
    double x0, x1, y0, y1;
    bool logX, logY;
    double fx(double x) const { return (tx(x) - x0) / (x1 - x0); }
    double fy(double y) const { return (ty(y) - y0) / (y1 - y0); }
    double tx(double x) const { return logX ? std::log10(std::max(x, 1e-30)) : x; }
    double ty(double y) const { return logY ? std::log10(std::max(y, 1e-30)) : y; }
};

Mapping mapping(const Plot& p, std::set<double>& xs) {
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series& s : p.series)
        for (auto [x, y] : s.points) {
            xs.insert(x);
            Mapping id{0, 1, 0, 1, p.logX, p.logY};
            x0 = std::min(x0, id.tx(x));
            x1 = std::max(x1, id.tx(x));
            y0 = std::min(y0, id.ty(y));
            y1 = std::max(y1, id.ty(y));
        }
    if (!p.logY)
        y0 = std::min(y0, 0.0);
    if (x1 <= x0)
        x1 = x0 + 1;
    if (y1 <= y0)
        y1 = y0 + 1;
    if (p.logY) {
        y0 = std::floor(y0); // whole decades
        y1 = std::ceil(y1);
    } else {
        const double step = roundStep(y1 - y0, 5);
        y0 = std::floor(y0 / step) * step;
        y1 = std::ceil(y1 / step) * step; // the top tick is round too
    }
    return {x0, x1, y0, y1, p.logX, p.logY};
}

// The y axis' ticks, in data values: round steps, or the decades on a log axis.
std::vector<double> yTicks(const Mapping& m) {
    std::vector<double> ticks;
    if (m.logY) {
        for (double e = m.y0; e <= m.y1 + 1e-9; e += 1.0)
            ticks.push_back(std::pow(10.0, e));
        return ticks;
    }
    const double step = roundStep(m.y1 - m.y0, 5);
    for (double v = m.y0; v <= m.y1 + 1e-9 * step; v += step)
        ticks.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
    return ticks;
}

void line(Image& im, double ax, double ay, double bx, double by, glm::u8vec4 c, int thick) {
    const int steps = int(std::max(std::abs(bx - ax), std::abs(by - ay))) + 1;
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        const int x = int(std::lround(ax + t * (bx - ax))),
                  y = int(std::lround(ay + t * (by - ay)));
        fillRect(im, x - thick / 2, y - thick / 2, thick, thick, c);
    }
}

glm::u8vec4 rgba(glm::vec3 c) {
    return {std::uint8_t(std::lround(255 * c.r)), std::uint8_t(std::lround(255 * c.g)),
            std::uint8_t(std::lround(255 * c.b)), 255};
}

} // namespace

std::string Plot::svg(int width, int height) const {
    std::set<double> xs;
    const Mapping m = mapping(*this, xs);
    const double pw = width - LEFT - RIGHT, ph = height - TOP - BOTTOM;
    auto X = [&](double x) { return LEFT + m.fx(x) * pw; };
    auto Y = [&](double y) { return TOP + (1.0 - m.fy(y)) * ph; };
    char buf[256];
    std::string s;
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                  "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" "
                  "height=\"100%%\" fill=\"white\"/>\n",
                  width, height);
    s += buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%d\" y=\"16\" font-size=\"14\">%s</text>\n", LEFT,
                  title.c_str());
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "<path d=\"M%d %d V%.1f H%.1f\" stroke=\"black\" fill=\"none\"/>\n", LEFT, TOP,
                  TOP + ph, LEFT + pw);
    s += buf;
    for (double x : xs) {
        std::snprintf(buf, sizeof buf,
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n", X(x),
                      TOP + ph + 16, number(x).c_str());
        s += buf;
    }
    for (double v : yTicks(m)) {
        std::snprintf(buf, sizeof buf,
                      "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n"
                      "<path d=\"M%d %.1f h-4\" stroke=\"black\"/>\n",
                      LEFT - 6, Y(v) + 4, number(v).c_str(), LEFT, Y(v));
        s += buf;
    }
    // The y label above its axis, left-aligned: never rotated out of the picture.
    std::snprintf(buf, sizeof buf,
                  "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%s</text>\n"
                  "<text x=\"8\" y=\"%d\">%s</text>\n",
                  LEFT + pw / 2, height - 10, xLabel.c_str(), TOP - 8, yLabel.c_str());
    s += buf;
    int legend = TOP;
    for (const Series& se : series) {
        s +=
            "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" + hex(se.color) + "\" points=\"";
        for (auto [x, y] : se.points) {
            std::snprintf(buf, sizeof buf, "%.1f,%.1f ", X(x), Y(y));
            s += buf;
        }
        s += "\"/>\n";
        std::snprintf(buf, sizeof buf,
                      "<rect x=\"%.1f\" y=\"%d\" width=\"12\" height=\"12\" fill=\"%s\"/>"
                      "<text x=\"%.1f\" y=\"%d\">%s</text>\n",
                      LEFT + pw + 12, legend, hex(se.color).c_str(), LEFT + pw + 28, legend + 11,
                      se.name.c_str());
        s += buf;
        legend += 18;
    }
    return s + "</svg>\n";
}

Image Plot::png(int width, int height) const {
    std::set<double> xs;
    const Mapping m = mapping(*this, xs);
    const double pw = width - LEFT - RIGHT, ph = height - TOP - BOTTOM;
    auto X = [&](double x) { return LEFT + m.fx(x) * pw; };
    auto Y = [&](double y) { return TOP + (1.0 - m.fy(y)) * ph; };
    Image im(width, height);
    fillRect(im, 0, 0, width, height, {255, 255, 255, 255});
    const BitmapFont font(1), big(2);
    const glm::vec3 ink(0.1f);
    big.draw(im, LEFT, 4, title, ink);
    line(im, LEFT, TOP, LEFT, TOP + ph, {0, 0, 0, 255}, 1);
    line(im, LEFT, TOP + ph, LEFT + pw, TOP + ph, {0, 0, 0, 255}, 1);
    for (double x : xs) {
        const std::string t = number(x);
        font.draw(im, int(X(x)) - font.width(t) / 2, int(TOP + ph + 6), t, ink);
    }
    for (double v : yTicks(m)) {
        const std::string label = number(v);
        font.draw(im, LEFT - 8 - font.width(label), int(Y(v)) - 4, label, ink);
        line(im, LEFT - 4, Y(v), LEFT, Y(v), {0, 0, 0, 255}, 1);
    }
    font.draw(im, LEFT + int(pw) / 2 - font.width(xLabel) / 2, height - 18, xLabel, ink);
    font.draw(im, 4, TOP - 12, yLabel, ink);
    int legend = TOP;
    for (const Series& se : series) {
        for (std::size_t i = 1; i < se.points.size(); ++i)
            line(im, X(se.points[i - 1].first), Y(se.points[i - 1].second), X(se.points[i].first),
                 Y(se.points[i].second), rgba(se.color), 2);
        for (auto [x, y] : se.points)
            fillRect(im, int(X(x)) - 2, int(Y(y)) - 2, 5, 5, rgba(se.color));
        fillRect(im, int(LEFT + pw + 12), legend, 10, 10, rgba(se.color));
        font.draw(im, int(LEFT + pw + 26), legend + 1, se.name, ink);
        legend += 16;
    }
    return im;
}

} // namespace llum::lecture
