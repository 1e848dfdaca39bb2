// A test fixture: a fresh temporary directory per test, and `shadelab` run inside it.
#pragma once
#include "support/run_process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace shadelab::test {

class CliTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // Runs shadelab with args, with the temporary directory as the working directory.
    ProcessResult shadelab(const std::vector<std::string>& args) const;

    // Writes text to a file in the temporary directory, remembers it as an input, returns its path.
    std::filesystem::path write_input(const std::string& name, const std::string& text);
    // Creates an (empty) folder in the temporary directory and remembers it as an input.
    std::filesystem::path make_input_folder(const std::string& name);
    // Remembers name (made by the test some other way: a FIFO, a link) as an input; returns its path.
    std::filesystem::path add_input(const std::string& name);

    // Names of everything in the temporary directory (recursively, relative) that is not an input.
    std::set<std::string> outputs() const;

    std::filesystem::path path(const std::string& name) const { return dir_ / name; }
    const std::filesystem::path& dir() const { return dir_; }

private:
    std::filesystem::path dir_;
    std::set<std::string> inputs_;
};

// Reads a whole file as bytes ("" if it cannot be read).
std::string read_file(const std::filesystem::path& path);

// Expects exit status 2, exactly one stderr line per entry of expected (each containing its
// text, in order), nothing on stdout, and no file written.
#define EXPECT_BAD_INPUT(result, ...)                                                                 \
    do {                                                                                              \
        const ::shadelab::test::ProcessResult& r_ = (result);                                         \
        const std::vector<std::string> expected_{__VA_ARGS__};                                        \
        EXPECT_FALSE(r_.timed_out);                                                                   \
        EXPECT_EQ(r_.exit_code, 2) << r_.err;                                                         \
        const auto lines_ = ::shadelab::test::split_lines(r_.err);                                    \
        ASSERT_EQ(lines_.size(), expected_.size()) << r_.err;                                         \
        for (std::size_t i_ = 0; i_ < expected_.size(); ++i_)                                         \
            EXPECT_NE(lines_[i_].find(expected_[i_]), std::string::npos)                              \
                << "line " << i_ << ": " << lines_[i_] << "\nexpected to contain: " << expected_[i_]; \
        EXPECT_EQ(r_.out, "");                                                                        \
        EXPECT_EQ(outputs(), std::set<std::string>{});                                                \
    } while (false)

}  // namespace shadelab::test
