#include "cli/output_paths.h"

#include "core/message_text.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

fs::path resolved(const fs::path& path) {
    std::error_code error;
    const fs::path absolute = fs::absolute(path, error);
    if (error) return path.lexically_normal();
    const fs::path canonical = fs::weakly_canonical(absolute, error);
    return error ? absolute.lexically_normal() : canonical;
}

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
    if (resolved(a) == resolved(b)) return true;
    std::error_code error;
    return fs::exists(a, error) && fs::exists(b, error) && fs::equivalent(a, b, error);  // hard links
}

void check_output_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs,
                        std::vector<std::string>& errors) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedPath& output = outputs[i];
        const auto clash = [&](const NamedPath& other, const char* what) {
            errors.push_back(output.name + " " + in_quotes(output.path.string()) + " is the same file as " + what +
                             other.name + " (each output needs a file of its own, and no input may be overwritten)");
        };
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(output.path, outputs[j].path)) {
                clash(outputs[j], "");
                break;
            }
        for (const NamedPath& input : inputs)
            if (same_file(output.path, input.path)) clash(input, "the input ");
    }
}

}  // namespace shadelab
