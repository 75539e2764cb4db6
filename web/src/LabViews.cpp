// Lab's views (Lab.h): the split view's settings and labels, and what a click on the picture
// explains (llum/lab/PictureClicks.h: `llum explain`'s text and the viewer's arrows there).

#include "Lab.h"

#include "llum/core/Messages.h"
#include "llum/core/Names.h"
#include "llum/lab/PictureClicks.h"
#include "llum/lab/SplitViews.h"
#include "llum/soft/Explain.h"

#include <exception>

namespace llum::web {

std::string Lab::setSplit(bool on, const std::string& left, const std::string& right, bool heat) {
    try {
        const Shading l = parseShading(left), r = parseShading(right);
        split_.enabled = on;
        split_.left = l;
        split_.right = r;
        split_.heatMap = heat;
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string Lab::viewLabels(const std::string& language) const {
    return lab::viewLabels(split_, scene_, {}, parseLanguage(language).value_or(Language::English));
}

std::string Lab::explain(int x, int y) const {
    return lab::explainPicture(scene_, split_, image_, x, y, pageOptions());
}

std::vector<float> Lab::vectors(int x, int y) const {
    return lab::pictureVectors(scene_, split_, x, y, pageOptions());
}

} // namespace llum::web
