// What the user interface itself remembers between frames (not part of the lab state: a lesson
// or a saved state never sets it).
#pragma once
#include "core/animation.h"
#include "core/lab_state.h"
#include "core/undo_history.h"
#include "ui/theme.h"

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace shadelab {

// A key pressed since the last frame (the key codes of ui/keys.h). The platform collects them as
// they happen, so a tap shorter than a frame still counts; ImGui 1.86 only sees keys held down.
struct KeyPress {
    int key = 0;
    bool shift = false;
    bool ctrl = false;
};

enum class Drag { None, Orbit, Pan, MovePick, CompareDivider };

// What the panel remembers between frames.
struct PanelState {
    bool uniform_scale = false;          // the Model section's lock: moving one scale slider sets all three
    std::vector<std::string> highlight;  // UiState::highlight and task_keys as the panel draws them; when
    std::vector<std::string> task_keys;  // they change, their groups open and
    std::vector<std::string> scroll_to;  // the first of these controls met scrolls into view, once
    bool readout_pinned = true;          // the readout stays at the top while the rest scrolls
    float readout_height = 0.0f;         // the pinned readout's height in the last frame
};

// How the view is framed (ui/view_framing.h).
struct Framing {
    float lens = 1.0f;   // the field of view widened by 1 / lens
    bool follow = true;  // the lens follows what must stay in sight (off once the mouse moves the camera)
    Camera camera;       // the state's camera at the last frame, to notice it being set
};

// A short caption in the view naming the mode just chosen (ui/mode_caption.h).
struct Caption {
    std::string text;
    float seconds_left = 0.0f;
};

// Saving a picture of the view from the window (ui/picture_export.h): F12 or the View group's button.
enum class ExportResolution { Window, FullHd, Uhd, Custom };  // the window's, 1920x1080, 3840x2160, W x H
struct ExportSettings {
    ExportResolution resolution = ExportResolution::Window;
    glm::ivec2 custom{2560, 1440};
    bool with_panels = false;      // the panes too, or the 3D view alone
    std::filesystem::path folder;  // where pictures go (the platform sets it: --export-dir or XDG)
    bool requested = false;        // the platform saves a picture after this frame and clears it
};

// Recording an animation from the window (ui/animation_export.h): the View group's Record part,
// at the picture's size and with its panes or not.
struct RecordSettings {
    AnimationKind kind = AnimationKind::Orbit;
    std::string sweep = "exponent=1..256";              // KEY=FROM..TO: Phong's α, the default lighting
    bool logarithmic = true;                            // the sweep in even steps of the logarithm
    std::string toggle = "lighting=phong,blinn-phong";  // KEY=A,B
    int frames = 30;
    int fps = 15;
    bool requested = false;  // the platform records after this frame and clears it
};

// The panel's Files group (ui/file_group.h): state files saved and opened, the recent ones, the view
// as a lesson step, and what the last of those did.
struct FileSettings {
    std::string path;                   // the state file typed in the panel
    std::filesystem::path recent_list;  // where the recent files are kept (the platform sets it; empty: not kept)
    std::vector<std::filesystem::path> recent;  // newest first
    std::string message;                        // what the last save, open, copy or append did
    bool failed = false;
    std::filesystem::path lesson;  // the open lesson's file (the lesson pane sets it), where a view is appended
    bool show_last_step = false;   // a view was appended: the pane shows that step once the lesson reloads
    std::vector<std::filesystem::path>
        to_open;                      // dropped on the window or a recent one clicked: the platform opens them
    std::filesystem::path models_of;  // the lesson whose folder models lists (looked at again when it changes)
    std::vector<std::filesystem::path> models;  // the OBJ files beside it, for the Mesh group
};

// The code pane (ui/code_pane.h).
struct CodePaneState {
    std::vector<std::string> highlight;  // tags a lesson step points at (core/code_tags.h)
    bool copy_requested = false;         // its Copy button: the pane copies what it shows, then clears it
    std::string shown;                   // the text the pane drew in the last frame, line by line
};

struct UiState {
    bool show_panel = true;      // the panels: the controls on the right, a side pane on the left
    bool show_side_pane = true;  // the side pane (the lesson) while the panels are shown
    bool show_help = false;
    bool presenter_notes_request = false;  // T: the window opens or closes the teacher notes window
    float panel_width = 380.0f;            // in points (before the UI scale)
    Drag drag = Drag::None;
    Compare last_compare = Compare::NormalTransform;  // what D turns the compare view on with: the last one shown
    glm::vec2 drag_last{0.0f};                        // framebuffer pixels
    std::string obj_path_field;                       // the mesh path being typed in the panel
    std::vector<KeyPress> keys_pressed;               // filled by the platform, used and cleared by each frame
    int step_request = 0;                // lesson steps to move by (arrows, page up/down); the pane clears it
    std::vector<std::string> highlight;  // parameter names the panel draws attention to (a lesson step's)
    std::vector<std::string> task_keys;  // what the step's task checks: framed too, and scrolled into view
    PanelState panel;
    Theme theme = Theme::Dark;  // the window may switch it
    bool antialiasing = true;   // multisampled view (render/multisample_target.h)
    Framing framing;
    Caption caption;
    ExportSettings exporting;
    RecordSettings recording;
    FileSettings files;
    CodePaneState code;
    UndoHistory history;  // Ctrl+Z, Ctrl+Shift+Z: every change to the state, recorded at the end of each frame
};

}  // namespace shadelab
