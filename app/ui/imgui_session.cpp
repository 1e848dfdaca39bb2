#include "ui/imgui_session.h"

#include <filesystem>
#include <imgui_impl_opengl3.h>

namespace shadelab {

namespace {

constexpr const char* kFontDirectory = "/usr/share/fonts/truetype/dejavu/";   // fonts-dejavu-core

const ImWchar* glyph_ranges() {
    static const ImWchar ranges[] = {
        0x0020, 0x00FF,   // Basic Latin, Latin-1 (the middle dot, superscript 2)
        0x0370, 0x03FF,   // Greek: alpha, theta ...
        0x1D00, 0x1DBF,   // phonetic extensions: the superscript T of M^-T
        0x2000, 0x206F,   // punctuation: dashes, bullets
        0x2070, 0x209F,   // superscripts and subscripts
        0x2190, 0x21FF,   // arrows
        0x2200, 0x22FF,   // mathematical operators
        0x25A0, 0x25FF,   // geometric shapes
        0,
    };
    return ranges;
}

ImFont* load_font(const char* file, float size) {
    ImGuiIO& io = ImGui::GetIO();
    const std::string path = std::string(kFontDirectory) + file;
    if (std::filesystem::exists(path)) return io.Fonts->AddFontFromFileTTF(path.c_str(), size, nullptr, glyph_ranges());
    ImFontConfig config;
    config.SizePixels = size;
    return io.Fonts->AddFontDefault(&config);   // still readable without fonts-dejavu-core
}

void apply_style(float ui_scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.FramePadding = ImVec2(6, 3);
    style.ItemSpacing = ImVec2(8, 5);
    style.Colors[ImGuiCol_WindowBg].w = 0.96f;
    style.ScaleAllSizes(ui_scale);
}

}  // namespace

ImGuiSession::ImGuiSession(float ui_scale) : ui_scale_(ui_scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;   // the layout is a function of the window size, not of a saved file
    io.LogFilename = nullptr;
    fonts_.text = load_font("DejaVuSans.ttf", 15.0f * ui_scale);
    fonts_.mono = load_font("DejaVuSansMono.ttf", 14.0f * ui_scale);
    apply_style(ui_scale);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiSession::~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiSession::new_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
}

void ImGuiSession::render() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace shadelab
