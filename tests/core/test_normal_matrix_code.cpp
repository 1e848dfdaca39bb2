// The C++ line the code pane shows for the normal matrix is the computation that runs: each line
// is evaluated here (M, V, P, glm::mat3, glm::transpose, glm::inverse, cofactor) and compared with
// the normal matrix make_lighting_frame gives the shaders, for every space and normal transform.
#include "core/normal_matrix_code.h"
#include "core/params.h"
#include "core/spaces.h"
#include "core/transforms.h"

#include <gtest/gtest.h>

#include <cctype>
#include <stdexcept>
#include <variant>

using namespace shadelab;

namespace {

constexpr float kAspect = 16.0f / 9.0f;

using Value = std::variant<glm::mat4, glm::mat3, float>;

// Reads "glm::mat3 N = EXPR;" where EXPR is products of M, V, P, numbers and calls.
class LineEvaluator {
public:
    LineEvaluator(const LabState& s, std::string line)
        : text_(std::move(line)),
          names_{{"M", model_matrix(s)}, {"V", view_matrix(s.camera)}, {"P", projection_matrix(s.camera, kAspect)}} {}

    glm::mat3 evaluate() {
        expect("glm::mat3 N = ");
        const Value v = product();
        expect(";");
        if (at_ != text_.size()) throw std::runtime_error("text after ';' in " + text_);
        return std::get<glm::mat3>(v);
    }

private:
    void skip_spaces() {
        while (at_ < text_.size() && text_[at_] == ' ') ++at_;
    }
    void expect(const std::string& word) {
        skip_spaces();
        if (text_.compare(at_, word.size(), word) != 0) throw std::runtime_error("expected '" + word + "' in " + text_);
        at_ += word.size();
    }
    Value product() {
        Value v = factor();
        for (skip_spaces(); at_ < text_.size() && text_[at_] == '*'; skip_spaces()) {
            ++at_;
            v = std::get<glm::mat4>(v) * std::get<glm::mat4>(factor());
        }
        return v;
    }
    Value factor() {
        skip_spaces();
        std::size_t end = at_;
        while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) || text_[end] == ':' ||
                                      text_[end] == '.' || text_[end] == '_'))
            ++end;
        const std::string word = text_.substr(at_, end - at_);
        at_ = end;
        if (word.empty()) throw std::runtime_error("expected a name or a number in " + text_);
        if (std::isdigit(static_cast<unsigned char>(word[0]))) return std::stof(word);
        if (const auto found = names_.find(word); found != names_.end()) return found->second;
        expect("(");
        const Value argument = product();
        expect(")");
        if (word == "glm::mat3") {
            if (const float* f = std::get_if<float>(&argument)) return glm::mat3(*f);
            return glm::mat3(std::get<glm::mat4>(argument));
        }
        const glm::mat3 a = std::get<glm::mat3>(argument);
        if (word == "glm::transpose") return glm::transpose(a);
        if (word == "glm::inverse") return glm::inverse(a);
        if (word == "cofactor") return cofactor(a);
        throw std::runtime_error("unknown function " + word + " in " + text_);
    }

    std::string text_;
    std::size_t at_ = 0;
    std::map<std::string, glm::mat4> names_;
};

void expect_near(const glm::mat3& a, const glm::mat3& b, const std::string& what) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-4f * (1.0f + std::abs(b[c][r]))) << what;
}

LabState state_with(const std::string& space, const std::string& transform, glm::vec3 scale) {
    LabState s;
    EXPECT_FALSE(apply_assignment(s, "space=" + space));
    EXPECT_FALSE(apply_assignment(s, "normal_transform=" + transform));
    s.scale = scale;
    s.rotate = {25, -40, 10};
    s.translate = {0.3f, -0.2f, 0.1f};
    s.camera.eye = {0.5f, 1.0f, 3.5f};
    return s;
}

void check_every_space(glm::vec3 scale) {
    for (const std::string& space : find_param("space")->words)
        for (const std::string& transform : find_param("normal_transform")->words) {
            const LabState s = state_with(space, transform, scale);
            const LightingFrame frame = make_lighting_frame(s, kAspect);
            const bool fell_back =
                normal_matrix(glm::mat3(frame.point_to_space), s.normal_transform).fell_back_to_cofactor;
            const auto line = normal_matrix_code(frame.space, s.normal_transform, fell_back);
            ASSERT_TRUE(line) << "no C++ line for space=" << space << " (add it to core/normal_matrix_code.cpp)";
            expect_near(LineEvaluator(s, *line).evaluate(), frame.normal_to_space,
                        *line + " for space=" + space + " normal_transform=" + transform);
        }
}

}  // namespace

TEST(NormalMatrixCode, EveryLineShownComputesTheNormalMatrixInUse) { check_every_space({2.0f, 0.5f, 1.0f}); }

TEST(NormalMatrixCode, ASingularModelShowsTheCofactorFallback) {
    check_every_space({1.0f, 0.0f, 1.0f});
    EXPECT_EQ(normal_matrix_code(Space::Eye, NormalTransform::InverseTranspose, true),
              "glm::mat3 N = cofactor(glm::mat3(V * M));");
}

TEST(NormalMatrixCode, TheLinesNameTheSpacesMatrices) {
    EXPECT_EQ(normal_matrix_code(Space::Eye, NormalTransform::InverseTranspose, false),
              "glm::mat3 N = glm::transpose(glm::inverse(glm::mat3(V * M)));");
    EXPECT_EQ(normal_matrix_code(Space::World, NormalTransform::Model, false), "glm::mat3 N = glm::mat3(M);");
    EXPECT_EQ(point_matrix_code(Space::Clip), "P * V * M");
}

// The evaluator itself can tell a wrong line from the right one.
TEST(NormalMatrixCode, AWrongLineDiffersFromTheMatrixInUse) {
    const LabState s = state_with("eye", "inverse-transpose", {2.0f, 0.5f, 1.0f});
    const glm::mat3 wrong = LineEvaluator(s, "glm::mat3 N = glm::transpose(glm::inverse(glm::mat3(M)));").evaluate();
    const glm::mat3 used = make_lighting_frame(s, kAspect).normal_to_space;
    float largest = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(wrong[c][r] - used[c][r]));
    EXPECT_GT(largest, 0.1f);
}
