// Saving and opening state files from the window (the panel's Files group), the list of recent ones
// (core/recent_files.h) they keep up to date, and appending the view to a lesson. The message of
// each says what it did.
#pragma once
#include "core/lab_state.h"
#include "ui/ui_state.h"

#include "lessons/lesson.h"

#include <filesystem>
#include <functional>

namespace shadelab {

// Writes the state's KEY=VALUE lines to path (atomically, core/atomic_file.h).
void save_state_file(const LabState& state, const std::filesystem::path& path, FileSettings& files);
// Reads a state file over the defaults, as `--state` does. state becomes it only when every line is
// accepted and the whole is valid; otherwise it stays and the message names the first problem.
void open_state_file(LabState& state, const std::filesystem::path& path, FileSettings& files);
// A file dropped on the window or chosen from the recent ones, by its name: an OBJ model (.obj)
// becomes the mesh, a lesson (.toml) is loaded and given to open_lesson (the platform owns the
// lesson pane), anything else is opened as a state file. Each is then the newest recent file.
void open_file(const std::filesystem::path& file, LabState& state, FileSettings& files,
               const std::function<void(Lesson)>& open_lesson);

// The OBJ files beside a lesson: in its folder and the folders in it (models/), sorted, at most
// kMaxListedModels.
inline constexpr std::size_t kMaxListedModels = 100;
std::vector<std::filesystem::path> obj_files_beside(const std::filesystem::path& lesson_file);

// The view as a lesson step (lessons/step_writer.h), appended to the lesson file: refused, with
// the message saying why, when the lesson would then not load. The lesson pane reloads it.
void append_view_to_lesson(const LabState& state, const std::vector<std::string>& highlight,
                           const std::vector<std::string>& code_highlight, const std::filesystem::path& lesson_file,
                           FileSettings& files);
// The recent files kept at list_file (from an earlier session) become the panel's.
void load_recent_files(const std::filesystem::path& list_file, FileSettings& files);
// Puts path first in the recent files and writes their list (when the platform named its place).
void remember_recent_file(const std::filesystem::path& path, FileSettings& files);

}  // namespace shadelab
