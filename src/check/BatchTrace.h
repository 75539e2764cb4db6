// The trace at each failing probe's worst pixel, for a batch's student pages: traced by the
// batch's worker (`llum-student --check`) beside the probe's images, shown compactly on the
// student's page (docs/teachers.md, "A student's page").
#pragma once

#include "llum/check/Check.h"
#include "llum/core/Image.h"
#include "llum/core/Messages.h"

#include <filesystem>
#include <string>
#include <utility>

namespace llum::check {

/// The pixel (x, y), row 0 at the top, where the student's image is farthest from the
/// reference's: the largest difference of one channel (r, g, b), the first in row order on a
/// tie. (-1, -1) when the two images are empty or of different sizes.
std::pair<int, int> worstPixel(const Image& student, const Image& reference);

/// Where a probe's trace goes: beside its difference image, `<probe>-trace.json`; empty
/// without a difference image.
std::string tracePath(const ProbeResult& probe);

/// For each failing probe of `report` with its images written (options.outDir): the student's
/// program traced at the probe's worst pixel, in a child process of its own (a loop costs at
/// most --timeout, outside the submission's budget), written to tracePath as
/// `{"probe", "pixel", "student_pixel", "reference_pixel", "same_pixel", "trace"}` (trace:
/// traceJson's object; same_pixel: the traced program drew the probe image's own bytes there)
/// or `{"probe", "pixel", "error"}`. Never throws: a trace that cannot be made is a file that
/// says why.
void traceWorstPixels(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
                      const CheckOptions& options, const CheckReport& report);

/// The trace file's text as the student's page shows it: the pixel, the student's and the
/// reference's colours there, then each executed statement of the fragment stage (and of the
/// vertex stage at the triangle's first corner) with its source line and the values it
/// computed, the first value that leaves the reference marked (class "dep"). `vertexSource`
/// and `fragmentSource` give the lines' text (empty: the line number alone).
std::string traceHtml(const std::string& traceFile, const std::string& vertexSource,
                      const std::string& fragmentSource, Language language);

} // namespace llum::check
