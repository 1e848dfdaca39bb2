#include "core/read_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace shadelab {

std::optional<std::string> read_whole_file(const std::filesystem::path& file, const std::string& kind,
                                           std::string& error) {
    std::error_code ignored;
    if (std::filesystem::is_directory(file, ignored)) {
        error = file.string() + ": cannot open: it is a directory, not " + kind;
        return std::nullopt;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file.string() + ": cannot open: " + std::strerror(errno);
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace shadelab
