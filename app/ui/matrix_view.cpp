#include "ui/matrix_view.h"

#include "core/spaces.h"
#include "core/transforms.h"
#include "ui/param_widgets.h"
#include "ui/text_style.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace shadelab {

std::array<std::string, 3> matrix_rows(const glm::mat3& m) {
    // The entries as text, row by row (GLM stores columns), right-aligned to the widest one.
    std::string cells[3][3];
    std::size_t widest = 0;
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column) {
            cells[row][column] = fixed(m[column][row]);
            widest = std::max(widest, cells[row][column].size());
        }
    std::array<std::string, 3> lines;
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column) {
            const std::string& cell = cells[row][column];
            lines[std::size_t(row)] += (column > 0 ? "  " : "") + std::string(widest - cell.size(), ' ') + cell;
        }
    return lines;
}

void matrix_grid(const char* name, const glm::mat3& m, const UiFonts& fonts, const char* remark) {
    const std::array<std::string, 3> lines = matrix_rows(m);

    const float line = fonts.mono->FontSize + 2.0f;
    const float grid_width = fonts.mono->CalcTextSizeA(fonts.mono->FontSize, 1e9f, 0.0f, lines[0].c_str()).x;
    const float name_width = ImGui::GetFontSize() * 4.0f;
    const float bracket = 5.0f, gap = 4.0f, height = 3.0f * line + 2.0f;
    const ImVec2 top = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(name_width + grid_width + 2.0f * (bracket + gap), height + 4.0f));

    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    const float name_y = top.y + (height - ImGui::GetFontSize() * (remark ? 2.0f : 1.0f)) * 0.5f;
    list->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(top.x, name_y), text, name);
    if (remark)
        list->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(top.x, name_y + ImGui::GetFontSize()),
                      ImGui::GetColorU32(ImVec4(0.45f, 0.75f, 1.0f, 1.0f)), remark);

    const float left = top.x + name_width, right = left + 2.0f * gap + grid_width;
    for (int row = 0; row < 3; ++row)
        list->AddText(fonts.mono, fonts.mono->FontSize, ImVec2(left + gap, top.y + 1.0f + float(row) * line), text,
                      lines[std::size_t(row)].c_str());
    const ImU32 ink = ImGui::GetColorU32(ImGuiCol_TextDisabled);
    for (const float x : {left, right}) {
        const float tick = x == left ? bracket : -bracket;
        list->AddLine(ImVec2(x, top.y), ImVec2(x, top.y + height), ink, 1.5f);
        list->AddLine(ImVec2(x, top.y), ImVec2(x + tick, top.y), ink, 1.5f);
        list->AddLine(ImVec2(x, top.y + height), ImVec2(x + tick, top.y + height), ink, 1.5f);
    }
}

namespace {

// The normal matrix of the space, named after the matrix it is made from: "(VM)⁻ᵀ", "cof(VM)", ...
std::string in_use_name(const LabState& s, Space space, bool singular) {
    const std::string a = space == Space::Eye || space == Space::Tangent ? "VM" : "A";  // clip: A = mat3(PVM)
    switch (s.normal_transform) {
        case NormalTransform::Model: return a;
        case NormalTransform::Cofactor: return "cof(" + a + ")";
        case NormalTransform::InverseTranspose: break;
    }
    if (singular) return "cof(" + a + ")";
    return a.size() > 1 ? "(" + a + ")⁻ᵀ" : a + "⁻ᵀ";
}

}  // namespace

void draw_normal_transform(LabState& s, PanelState& panel, const FrameInfo& info, const UiFonts& fonts) {
    param_widget(s, panel, "normal_transform", "Normals by");
    const glm::mat3 m(model_matrix(s));
    const float det = glm::determinant(m);
    const bool singular = is_singular(m);
    const NormalTransform chosen = s.normal_transform;
    const bool inverse_transpose = chosen == NormalTransform::InverseTranspose;
    // World space uses the matrices of M; eye and clip space one of VM or PVM (shown below the three).
    const LightingFrame frame = make_lighting_frame(s, info.view.aspect());
    const char* in_use = frame.space == Space::World ? "in use" : nullptr;
    note_text("Points are mapped by M, normals by M⁻ᵀ and then renormalised, so the normal matrix counts only "
              "up to a positive factor (a negative one turns the normals inwards).");

    matrix_grid("M", m, fonts, chosen == NormalTransform::Model ? in_use : nullptr);
    ImGui::PushFont(fonts.mono);
    ImGui::Text("det M = %s", fixed(det).c_str());
    ImGui::PopFont();
    if (singular) warning_box("M⁻ᵀ does not exist (det M = 0): the cofactor matrix still gives a direction.");
    else matrix_grid("M⁻ᵀ", glm::transpose(glm::inverse(m)), fonts, inverse_transpose ? in_use : nullptr);
    const bool cofactor_in_use = chosen == NormalTransform::Cofactor || (inverse_transpose && singular);
    matrix_grid("cof(M)", cofactor(m), fonts, cofactor_in_use ? in_use : nullptr);
    note_text("cof(M) = det(M)·M⁻ᵀ: M⁻ᵀ times det M, cheaper (three cross products), and defined for every M. "
              "Its transpose is the adjugate, adj(M) = det(M)·M⁻¹.");
    if (!singular && det < 0.0f)
        status_text("det M < 0: M mirrors, so cof(M) points the normals the other way (inwards), as "
                    "the cross product of transformed edges does.");

    note_text("For M = TRS: M⁻ᵀ = R S⁻¹ (T does not move directions, and R⁻ᵀ = R).");
    if (!singular) {
        ImGui::PushFont(fonts.mono);
        ImGui::Text("S⁻¹ = diag(%s, %s, %s)", fixed(1.0f / s.scale.x).c_str(), fixed(1.0f / s.scale.y).c_str(),
                    fixed(1.0f / s.scale.z).c_str());
        ImGui::PopFont();
    }
    if (frame.space == Space::Object) {
        note_text("In object space the normals are used as given: the normal transform plays no part.");
        return;
    }
    if (frame.space == Space::World) return;
    const std::string name = in_use_name(s, frame.space, singular);
    matrix_grid(name.c_str(), frame.normal_to_space, fonts, "in use");
    note_text(frame.space == Space::Eye ? "Eye space takes normals by the matrix made from VM, not from M."
              : frame.space == Space::Tangent
                  ? "Tangent space builds each vertex's frame in eye space: N by the "
                    "matrix made from VM, T by VM."
                  : "Clip space: A = the upper 3×3 of PVM. A projective map has no single 3×3 "
                    "normal matrix; this is what a shader that uses PVM's would do.");
}

}  // namespace shadelab
