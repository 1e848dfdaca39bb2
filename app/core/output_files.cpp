#include "core/output_files.h"

#include "core/atomic_file.h"
#include "core/message_text.h"
#include "core/png_io.h"

#include <algorithm>

namespace shadelab {

namespace fs = std::filesystem;

std::optional<std::string> OutputFiles::create_folder(const fs::path& folder) {
    fs::path reached;
    for (const fs::path& part : folder) {
        reached /= part;
        std::error_code error;
        const fs::file_status status = fs::status(reached, error);
        if (status.type() == fs::file_type::directory) continue;
        const std::string cannot = "cannot create the folder " + escape_controls(folder.string()) + ": ";
        if (status.type() != fs::file_type::not_found) {
            if (error) return cannot + escape_controls(reached.string()) + ": " + error.message();
            return cannot + escape_controls(reached.string()) + " is not a folder";
        }
        if (!fs::create_directory(reached, error) && error) return cannot + error.message();
        folders_.push_back(reached);
    }
    return std::nullopt;
}

std::optional<std::string> OutputFiles::write(const fs::path& file, std::string_view contents) {
    if (auto error = write_file_atomically(file, contents)) return error;
    if (std::find(files_.begin(), files_.end(), file) == files_.end()) files_.push_back(file);
    return std::nullopt;
}

std::optional<std::string> OutputFiles::write_png(const fs::path& file, const Image& image) {
    const std::string png = encode_png(image);
    if (png.empty()) return escape_controls(file.string()) + ": cannot encode the PNG";
    return write(file, png);
}

void OutputFiles::remove_all() {
    std::error_code ignored;
    for (auto it = files_.rbegin(); it != files_.rend(); ++it)
        if (!fs::is_symlink(*it, ignored)) fs::remove(*it, ignored);  // a link was written through: it stays
    for (auto it = folders_.rbegin(); it != folders_.rend(); ++it) fs::remove(*it, ignored);  // only if empty
    files_.clear();
    folders_.clear();
}

}  // namespace shadelab
