#pragma once

// The student's own pair on the page: the course's GLSL translated to GLSL ES 3.00
// (llum/lab/GlslEs.h), compiled by the browser's WebGL2 on a context of its own (the canvas
// #student-canvas: a pair that loops loses that context, not the page's renderer's), bound
// as llum check binds it (src/check's StudentRenderer and Interface: attributes by the
// student's names, uniforms by role, neutral values for the rest) and drawn beside the
// reference of the same stage with the difference heat map, as the split view draws it.

#include "llum/core/Image.h"

#include <memory>
#include <string>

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
    /// translated, or ""), "diagnostics" ([{"stage": "vertex"|"fragment", "line", "text"}],
    /// line 0 for one without a line: a link error), "notes" (the interface as bound: roles
    /// found, missing and left at a neutral value). The last program goes, whatever the result.
    std::string compile(const std::string& vertex, const std::string& fragment);
    bool compiled() const;

    /// Draws the lab's scene with the pair, and the reference with `reference` ("gouraud",
    /// "phong", or "auto": of those two the one nearer the pair's picture, by the mean
    /// difference) by the lab's renderer: yours | reference | heat map, each the scene's size.
    /// Returns "" or why not (no program, a lost context, the driver's error).
    std::string draw(Lab& lab, const std::string& reference);
    const Image& image() const { return image_; }
    int heatMapMax() const { return heatMax_; }
    double meanDiff() const { return meanDiff_; }
    /// The reference's shading of the last draw ("gouraud" or "phong").
    const std::string& referenceShading() const { return referenceShading_; }
    /// The milliseconds the pair's own draw and read back took in the last draw.
    double pairMs() const { return pairMs_; }
    /// The first draw of a program (and the first after the scene's meshes changed: a new
    /// scene, other subdivisions) tries it small first (1x1, then 32x32) and draws the
    /// scene's size only when the time that predicts is within 2 s: a draw cannot be stopped
    /// once it started. The 32x32 trial's milliseconds, and the prediction of the last draw.
    double trialMs() const { return trialMs_; }
    double predictedMs() const { return predictedMs_; }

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
    double meanDiff_ = 0.0, pairMs_ = 0.0, trialMs_ = 0.0, predictedMs_ = 0.0;
    std::string referenceShading_;
};

} // namespace llum::web
