// The temporary directory of each CLI test, created with mkdtemp and removed afterwards.
#include "cli/cli_fixture.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace shadelab::test {

namespace fs = std::filesystem;

void CliTest::SetUp() {
    std::string pattern = (fs::temp_directory_path() / "shadelab-cli-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << "mkdtemp failed";
    dir_ = pattern;
}

void CliTest::TearDown() {
    std::error_code ignored;
    if (!dir_.empty()) fs::remove_all(dir_, ignored);
}

ProcessResult CliTest::shadelab(const std::vector<std::string>& args) const {
    return run_process(SHADELAB_EXE, args, dir_);
}

fs::path CliTest::write_input(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    inputs_.insert(name);
    return file;
}

fs::path CliTest::make_input_folder(const std::string& name) {
    const fs::path folder = dir_ / name;
    fs::create_directory(folder);
    inputs_.insert(name);
    return folder;
}

fs::path CliTest::add_input(const std::string& name) {
    inputs_.insert(name);
    return dir_ / name;
}

std::set<std::string> CliTest::outputs() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
        const std::string name = entry.path().lexically_relative(dir_).string();  // a link names itself
        if (!inputs_.count(name)) names.insert(name);
    }
    return names;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace shadelab::test
