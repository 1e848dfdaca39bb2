// The good paths: a valid PNG of the requested size, the pick report, params, --help and --version.
#include "cli/cli_fixture.h"

#include "core/params.h"
#include "shadelab/version.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace shadelab::test {
namespace {

using RenderOutput = CliTest;

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
    return value;
}

// Checks the PNG signature and that the first chunk is an IHDR of width x height.
void expect_png(const std::filesystem::path& file, std::uint32_t width, std::uint32_t height) {
    const std::string bytes = read_file(file);
    ASSERT_GE(bytes.size(), 33u) << file;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(big_endian(bytes, 8), 13u);
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    EXPECT_EQ(big_endian(bytes, 16), width);
    EXPECT_EQ(big_endian(bytes, 20), height);
    EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
}

glm::vec3 vec3_of(const nlohmann::json& j) {
    return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()};
}

TEST_F(RenderOutput, WritesPngOfRequestedSize) {
    const auto r = shadelab({"render", "--size", "48x20", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, "");
    expect_png(path("a.png"), 48, 20);
    EXPECT_EQ(outputs(), std::set<std::string>{"a.png"});
}

TEST_F(RenderOutput, ReplacesAnExistingPng) {
    write_input("a.png", "not a png");
    const auto r = shadelab({"render", "--size", "20x10", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_png(path("a.png"), 20, 10);
    EXPECT_EQ(outputs(), std::set<std::string>{});  // only the (replaced) a.png, no temporary beside it
}

TEST_F(RenderOutput, PickAtCentreReportsEveryField) {
    const auto r = shadelab(
        {"render", "--plain", "--size", "64x48", "--pick", "32,24", "--report", "r.json", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(outputs(), (std::set<std::string>{"a.png", "r.json"}));
    const auto j = nlohmann::json::parse(read_file(path("r.json")));
    for (const char* key : {"hit", "pixel", "space", "position", "world_position", "n", "l", "v", "r", "h", "n_dot_l",
                            "r_dot_v", "n_dot_h", "ambient", "diffuse", "specular", "color", "pixel_color"})
        EXPECT_TRUE(j.contains(key)) << "missing " << key;
    ASSERT_EQ(j.at("hit"), true);
    EXPECT_EQ(j.at("pixel"), nlohmann::json({32, 24}));
    EXPECT_EQ(j.at("space"), "eye");
    const glm::vec3 n = vec3_of(j["n"]), l = vec3_of(j["l"]), v = vec3_of(j["v"]), rv = vec3_of(j["r"]),
                    h = vec3_of(j["h"]);
    const std::pair<const char*, glm::vec3> unit_vectors[] = {{"n", n}, {"l", l}, {"v", v}, {"r", rv}, {"h", h}};
    for (const auto& [name, u] : unit_vectors)
        EXPECT_NEAR(glm::length(u), 1.0f, 1e-3f) << name << " is not unit length";
    EXPECT_NEAR(j["n_dot_l"].get<float>(), glm::dot(n, l), 1e-3f);
    EXPECT_NEAR(j["r_dot_v"].get<float>(), glm::dot(rv, v), 1e-3f);
    EXPECT_NEAR(j["n_dot_h"].get<float>(), glm::dot(n, h), 1e-3f);
    EXPECT_LT(glm::length(rv - (2.0f * glm::dot(n, l) * n - l)), 1e-3f);  // r = 2(n.l)n - l
    EXPECT_LT(glm::length(h - glm::normalize(l + v)), 1e-3f);             // h = (l+v)/|l+v|
    EXPECT_GT(glm::dot(n, v), 0.9f);                                      // the centre of the sphere faces the camera
    // The pixel shows the colour the CPU reference computes there (8-bit rounding aside).
    EXPECT_LT(glm::length(vec3_of(j["pixel_color"]) - vec3_of(j["color"])), 0.02f) << j.dump();
}

TEST_F(RenderOutput, PickInCornerMisses) {
    const auto r = shadelab({"render", "--size", "64x48", "--pick", "0,0", "--report", "r.json", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_file(path("r.json")));
    EXPECT_EQ(j.at("hit"), false);
    EXPECT_EQ(j.at("pixel"), nlohmann::json({0, 0}));
    EXPECT_FALSE(j.contains("n"));
    EXPECT_FALSE(j.contains("pixel_color"));
    EXPECT_EQ(outputs(), (std::set<std::string>{"a.png", "r.json"}));
}

TEST_F(RenderOutput, ZeroScaleRendersWithSingularWarning) {
    const auto r = shadelab({"render", "--set", "scale=1,0,1", "--size", "32x24", "--out", "a.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("shadelab: warning: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
    expect_png(path("a.png"), 32, 24);
    EXPECT_EQ(outputs(), std::set<std::string>{"a.png"});
}

TEST_F(RenderOutput, ParamsListsEveryKey) {
    const auto r = shadelab({"params"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_FALSE(params().empty());
    for (const Param& p : params())
        EXPECT_NE(r.out.find("\n  " + p.name + " (" + p.type_name() + ", default "), std::string::npos) << p.name;
    EXPECT_EQ(r.err, "");
}

TEST_F(RenderOutput, HelpAndVersionExitZero) {
    const auto help = shadelab({"--help"});
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("Usage: shadelab [OPTIONS] [SUBCOMMAND]"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--lesson FILE"), std::string::npos) << help.out;
    EXPECT_EQ(help.err, "");
    const auto version = shadelab({"--version"});
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_EQ(version.out, std::string("shadelab ") + SHADELAB_VERSION + "\n");
    EXPECT_EQ(version.err, "");
    EXPECT_EQ(outputs(), std::set<std::string>{});
}

}  // namespace
}  // namespace shadelab::test
