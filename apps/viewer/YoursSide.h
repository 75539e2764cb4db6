#pragma once

#include "llum/check/StudentSide.h"
#include "llum/lab/Session.h"

#include <string>

namespace llum::viewer {

struct ViewerOptions;

/// The window's "yours" side: llum's StudentSide (the pair, the background check, the trace
/// and the watch, what a script waits for) and the panel's "Your shaders" section that shows it.
class YoursSide : public check::StudentSide {
  public:
    explicit YoursSide(const ViewerOptions& options);

    /// The panel's "Your shaders" section.
    void drawPanel(lab::Session& state);

  private:
    std::string watchField_ = "L";
};

} // namespace llum::viewer
