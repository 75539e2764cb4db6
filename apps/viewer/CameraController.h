#pragma once

// The viewer's camera moves are the lab's (llum/lab/CameraMoves.h), shared with the page.
#include "llum/lab/CameraMoves.h"

namespace llum::viewer {
namespace camera = llum::lab::camera;
} // namespace llum::viewer
