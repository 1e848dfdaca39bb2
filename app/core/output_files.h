// What one run of a command wrote, so that a run that fails can take it back: a command that exits
// with an error leaves no picture, report or folder of its own behind (a file it replaced stays
// replaced: its old contents are gone). A command makes its output folder only once it has
// something to put there (after its GL context exists, for one).
#pragma once
#include "core/image.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class OutputFiles {
public:
    // Creates folder and the folders above it that are missing, remembering each one it made.
    // nullopt on success, else one line that says what is true: "cannot create the folder X: Y is
    // not a folder" or the system's reason ("Permission denied").
    std::optional<std::string> create_folder(const std::filesystem::path& folder);

    // Writes the file atomically (atomic_file.h); its folder must exist.
    std::optional<std::string> write(const std::filesystem::path& file, std::string_view contents);
    // The same for an image, as a PNG file.
    std::optional<std::string> write_png(const std::filesystem::path& file, const Image& image);

    // Removes every file written and then every folder created (if it is empty by then).
    void remove_all();

    std::size_t files_written() const { return files_.size(); }

private:
    std::vector<std::filesystem::path> files_;    // in the order written
    std::vector<std::filesystem::path> folders_;  // in the order created, outermost first
};

}  // namespace shadelab
