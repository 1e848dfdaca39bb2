#include "ui/imgui_session.h"

#include "ui/theme.h"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <imgui_impl_opengl3.h>

namespace shadelab {

namespace {

// DejaVuSans{,-Bold,Mono}.ttf are in fonts-dejavu-core, the oblique ones in fonts-dejavu-extra.
constexpr const char* kFontDirectory = "/usr/share/fonts/truetype/dejavu/";

const ImWchar* glyph_ranges() {
    static const ImWchar ranges[] = {
        0x0020, 0x00FF,  // Basic Latin, Latin-1 (the middle dot, superscript 2)
        0x0370, 0x03FF,  // Greek: alpha, theta ...
        0x1D00, 0x1DBF,  // phonetic extensions: the superscript T of M^-T
        0x2000, 0x206F,  // punctuation: dashes, bullets
        0x2070, 0x209F,  // superscripts and subscripts
        0x2190, 0x21FF,  // arrows
        0x2200, 0x22FF,  // mathematical operators
        0x25A0, 0x25FF,  // geometric shapes
        0x2700, 0x27BF,  // dingbats: the ticks and crosses of lesson checks
        0,
    };
    return ranges;
}

// The first of files that exists (a style falls back to a plainer one), else ImGui's own font.
ImFont* load_font(std::initializer_list<const char*> files, float size) {
    ImGuiIO& io = ImGui::GetIO();
    for (const char* file : files) {
        const std::string path = std::string(kFontDirectory) + file;
        if (std::filesystem::exists(path))
            return io.Fonts->AddFontFromFileTTF(path.c_str(), size, nullptr, glyph_ranges());
    }
    ImFontConfig config;
    config.SizePixels = size;
    return io.Fonts->AddFontDefault(&config);  // still readable without fonts-dejavu-core
}

}  // namespace

ImGuiSession::ImGuiSession(float ui_scale, Theme theme) : theme_{theme, ui_scale, theme_palette(theme)} {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    make_current();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is a function of the window size, not of a saved file
    io.LogFilename = nullptr;
    io.UserData = &theme_;
    const float size = kDesignFontSize * ui_scale;
    fonts_.text = load_font({"DejaVuSans.ttf"}, size);  // first: ImGui's default font
    fonts_.mono = load_font({"DejaVuSansMono.ttf"}, kDesignMonoFontSize * ui_scale);
    fonts_.bold = load_font({"DejaVuSans-Bold.ttf"}, size);
    fonts_.italic = load_font({"DejaVuSans-Oblique.ttf", "DejaVuSans.ttf"}, size);
    fonts_.bold_italic = load_font({"DejaVuSans-BoldOblique.ttf", "DejaVuSans-Bold.ttf"}, size);
    fonts_.heading = load_font({"DejaVuSans-Bold.ttf"}, std::round(1.35f * size));
    fonts_.heading2 = load_font({"DejaVuSans-Bold.ttf"}, std::round(1.15f * size));
    switch_theme(theme);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiSession::~ImGuiSession() {
    ImGuiContext* const previous = ImGui::GetCurrentContext();
    make_current();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous == context_ ? nullptr : previous);
}

void ImGuiSession::new_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
}

void ImGuiSession::render(const PanelBackdrop* backdrop) {
    ImGui::Render();
    panel_cache_.render(*ImGui::GetDrawData(), backdrop);
}

}  // namespace shadelab
