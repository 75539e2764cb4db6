#include "YoursSide.h"

#include "Viewer.h"
#include "Words.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace llum::viewer {

YoursSide::YoursSide(const ViewerOptions& options)
    : StudentSide(options.checkOptions, options.self, options.checkArguments) {}

void YoursSide::drawPanel(lab::Session& state) {
    const Language l = state.language;
    ImGui::InputText(widget(l, "view.vertex-shader").c_str(), &vertexPath);
    ImGui::InputText(widget(l, "view.fragment-shader").c_str(), &fragmentPath);
    if (ImGui::Button(widget(l, "view.open-pair").c_str()) && !vertexPath.empty() &&
        !fragmentPath.empty())
        open(vertexPath, fragmentPath, state);
    ImGui::SameLine();
    if (ImGui::Button(widget(l, "view.reload").c_str()) && active())
        reload();
    if (!active()) {
        ImGui::TextDisabled("%s", messageText("view.no-pair", l));
        return;
    }
    ImGui::TextWrapped("%s", shaders().status().c_str());
    if (!shaders().error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(shaders().error().c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
    }
    // A variable of the fragment shader at every pixel, in place of the yours view.
    ImGui::SetNextItemWidth(140);
    ImGui::InputText("##watch", &watchField_);
    ImGui::SameLine();
    if (ImGui::Button(widget(l, "view.watch").c_str()) && !watchField_.empty())
        state.watch = watchField_;
    ImGui::SameLine();
    if (ImGui::Button(widget(l, "view.off").c_str()))
        state.watch.clear();
    if (!state.watch.empty())
        ImGui::TextWrapped("%s", tools().watching()
                                     ? message("view.watching", l, {state.watch}).c_str()
                                     : tools().watchNote().c_str());
    ImGui::Separator();
    if (checkRunning()) {
        ImGui::TextDisabled("%s", messageText("view.check-running", l));
    } else if (check().generation() >= 0) {
        const check::CheckLines said = checkLines(state);
        ImGui::Text("%s", said.result.c_str());
        for (const std::string& line : said.lines)
            ImGui::TextWrapped("%s", line.c_str());
        for (const std::string& p : check().failedProbes())
            if (ImGui::Button(message("view.show-probe", l, {p}).c_str()))
                showProbe(p, state); // errors cannot happen: the id is llum check's own
    }
}

} // namespace llum::viewer
