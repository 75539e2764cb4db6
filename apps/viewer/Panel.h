#pragma once

#include "llum/lab/Session.h"

#include <functional>
#include <string>

namespace llum::viewer {

/// What the panel asks of the window this frame (file operations).
struct PanelRequests {
    std::string open, save, screenshot;
};

struct PanelStats {
    float fps = 0.0f;
    int viewWidth = 0, viewHeight = 0;
    int heatMapMax = 0;
    std::string device;
};

inline constexpr int PANEL_WIDTH = 360;

/// The panel at the window's right: every setting of the scene format, applied at once
/// (geometry changes mark the object for a rebuild).
class Panel {
  public:
    /// `yours` draws the "Your shaders" section's body (YoursSide::drawPanel).
    void draw(lab::Session& state, PanelRequests& requests, const PanelStats& stats, int x,
              int height, const std::function<void()>& yours = {});

  private:
    std::string openPath_, savePath_ = "scene.json", screenshotPath_ = "view.png";
};

/// The pixel inspector, a window of its own (moved and resized freely, its text wrapped),
/// first placed over the lower half of the panel of a window `windowWidth` x `height`.
void drawInspector(const lab::Session& state, int windowWidth, int height);

/// A trace of the student's program (StudentTools::traceText) line by line: the departure
/// (the line marked >>>) in orange, the values under their lines in blue, "matches the drawn
/// pixel" in green, a mismatch or a "yours: ..." line in red.
void drawTrace(const std::string& trace, Language language = Language::English);

/// The keys, shown by H over the 3D view.
void drawHelp(int viewWidth, int viewHeight, Language language = Language::English);

} // namespace llum::viewer
