#pragma once

// The student's own pair on the page: the course's GLSL translated to GLSL ES 3.00
// (llum/glsl/GlslEs.h), compiled by the browser's WebGL2 on a context of its own (the canvas
// #student-canvas: a pair that loops loses that context, not the page's renderer's), bound
// as llum check binds it (src/check's StudentRenderer and Interface: attributes by the
// student's names, uniforms by role, neutral values for the rest) and drawn beside the
// reference of the same stage with the difference heat map, as the split view draws it.

#include "llum/core/Image.h"

#include <memory>
#include <string>
#include <vector>

namespace llum::web {

class Lab;

class StudentPair {
  public:
    StudentPair();
    ~StudentPair();
    StudentPair(const StudentPair&) = delete;
    StudentPair& operator=(const StudentPair&) = delete;

    /// Translates and compiles the pair; returns a JSON object: "ok", "message" (what the page
    /// shows: the driver's log with the student's lines, or the construct that cannot be
    /// translated, or ""), "diagnostics" ([{"stage":
    /// "vertex"|"fragment", "line", "text"}], line 0 for one without a line: a link error), "notes"
    /// (the interface as bound: roles found, missing and left at a neutral value). The last program
    /// goes, whatever the result.
    std::string compile(const std::string& vertex, const std::string& fragment);
    bool compiled() const;

    /// Draws the lab's scene with the pair, and the reference with `reference` ("gouraud",
    /// "phong", or "auto": the stage llum check reads in the program, per-vertex gouraud and
    /// per-fragment phong, as the viewer's reference follows it; phong where it cannot be
    /// read) by the lab's renderer: yours | reference | heat map, each the scene's size
    /// (lab::composeViews, lab::heatMapView). Returns "" or why not (no program, a lost
    /// context, the driver's error).
    std::string draw(Lab& lab, const std::string& reference);
    const Image& image() const { return image_; }
    int heatMapMax() const { return heatMax_; }
    /// Where llum check reads that the program computes its lighting ("per-vertex",
    /// "per-fragment", "" unknown), read at the program's first draw that the trial lets
    /// start (the reading draws the program too), and what the page says of it.
    const std::string& stage() const;
    const std::vector<std::string>& readingNotes() const { return readingNotes_; }
    /// The reference's shading of the last draw ("gouraud" or "phong").
    const std::string& referenceShading() const { return referenceShading_; }
    /// The milliseconds the pair's own draw and read back took in the last draw.
    double pairMs() const { return pairMs_; }
    /// The first draw of a program (and the first after the scene's meshes changed: a new
    /// scene, other subdivisions) tries it small first (1x1, then 32x32, and 64x64 where the
    /// 32x32 one took under 0.5 s but alone predicts too long) and draws the scene's size only
    /// when the time that predicts is within 2 s: a draw cannot be stopped once it started.
    /// The 32x32 trial's milliseconds, and the prediction of the last draw.
    double trialMs() const { return trialMs_; }
    double predictedMs() const { return predictedMs_; }

    /// The trace of pixel (x, y) of yours (row 0 at the top) in the lab's scene, as `llum
    /// trace` writes it (check::traceText: each executed line with its values and the
    /// reference's quantity each equals), from the same instrumented copies, drawn on this
    /// context; or why not. The first trace of a program compiles the copies.
    std::string trace(Lab& lab, int x, int y);
    /// The milliseconds the last trace took (the copies' compile included).
    double traceMs() const { return traceMs_; }

    /// The context of #student-canvas was lost (the page's webglcontextlost; a shader that
    /// ran too long): the program goes; the next compile makes a new context.
    void loseContext();
    /// GL_RENDERER and GL_VERSION of the pair's context ("" before the first compile).
    std::string deviceName() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    Image image_;
    int heatMax_ = -1;
    double traceMs_ = 0.0, pairMs_ = 0.0, trialMs_ = 0.0, predictedMs_ = 0.0;
    std::string referenceShading_;
    std::vector<std::string> readingNotes_;
};

} // namespace llum::web
