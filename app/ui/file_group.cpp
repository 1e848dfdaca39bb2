#include "ui/file_group.h"

#include "lessons/step_writer.h"
#include "ui/file_actions.h"
#include "ui/fitted_widgets.h"
#include "ui/theme.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>

namespace shadelab {

namespace {

void message_line(const FileSettings& files) {
    if (files.message.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text,
                          files.failed ? palette().warning : ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", files.message.c_str());  // a long path wraps, never clipped
    ImGui::PopStyleColor();
}

// The recent files by name (the folder in the tooltip); a click opens one (state, mesh or lesson).
void recent_list(FileSettings& files) {
    if (files.recent.empty()) return;
    ImGui::TextUnformatted("Recent");
    for (std::size_t i = 0; i < files.recent.size(); ++i) {
        const std::string label = files.recent[i].filename().string() + "##recent" + std::to_string(i);
        if (ImGui::Selectable(label.c_str())) files.to_open.push_back(files.recent[i]);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", files.recent[i].string().c_str());
    }
}

// The view as a lesson step (lessons/step_writer.h): to the clipboard, or onto the open lesson.
void lesson_step_buttons(const LabState& s, UiState& ui) {
    FileSettings& files = ui.files;
    ImGui::Separator();
    if (ImGui::Button("Copy this view as a lesson step")) {
        ImGui::SetClipboardText(lesson_step_toml(s, ui.highlight, ui.code.highlight).c_str());
        files.message = "Copied the view as a lesson step (TOML) to the clipboard";
        files.failed = false;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The state that differs from the defaults, the pick, the camera, the overlays and the "
                          "highlighted controls, as a [[step]] table to paste into a lesson");
    if (files.lesson.empty()) return;
    if (ImGui::Button("Append this view to the lesson"))
        append_view_to_lesson(s, ui.highlight, ui.code.highlight, files.lesson, files);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", files.lesson.string().c_str());
}

}  // namespace

void obj_file_choices(LabState& s, UiState& ui) {
    FileSettings& files = ui.files;
    if (files.models_of != files.lesson) {
        files.models_of = files.lesson;
        files.models = files.lesson.empty() ? std::vector<std::filesystem::path>{} : obj_files_beside(files.lesson);
    }
    std::vector<std::filesystem::path> choices = files.models;
    for (const std::filesystem::path& f : files.recent)
        if (f.extension() == ".obj" && std::find(choices.begin(), choices.end(), f) == choices.end())
            choices.push_back(f);
    if (choices.empty()) return;
    ImGui::SetNextItemWidth(-FLT_MIN);
    const bool open = ImGui::BeginCombo("##obj files", "choose an OBJ file");  // short: it fits at UI scale 2
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the OBJ files beside the lesson, and the recent ones");
    if (!open) return;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        const std::string label = choices[i].filename().string() + "##obj" + std::to_string(i);
        if (ImGui::Selectable(label.c_str(), s.mesh == choices[i].string())) open_file(choices[i], s, files, {});
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", choices[i].string().c_str());
    }
    ImGui::EndCombo();
}

void file_group(LabState& s, UiState& ui) {
    FileSettings& files = ui.files;
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##state file", "a state file, e.g. lab.state", &files.path);
    ImGui::BeginDisabled(files.path.empty());
    if (ImGui::Button("Save state")) save_state_file(s, files.path, files);
    same_line_if_fits(button_width("Open state"));
    if (ImGui::Button("Open state")) open_state_file(s, files.path, files);
    ImGui::EndDisabled();
    recent_list(files);
    lesson_step_buttons(s, ui);
    message_line(files);
}

}  // namespace shadelab
