// Normal transforms under nonuniform, zero and mirroring scales.
#include "core/transforms.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace shadelab;

namespace {
void expect_parallel(glm::vec3 a, glm::vec3 b, float sign = 1.0f) {
    const glm::vec3 ua = glm::normalize(a), ub = glm::normalize(b);
    EXPECT_NEAR(glm::dot(ua, ub), sign, 1e-5f)
        << "(" << a.x << "," << a.y << "," << a.z << ") vs (" << b.x << "," << b.y << "," << b.z << ")";
}
LabState with_scale(glm::vec3 scale) {
    LabState s;
    s.scale = scale;
    s.rotate = {10, 20, 30};
    s.translate = {1, 2, 3};
    return s;
}
}  // namespace

TEST(Transforms, ModelIsTranslateRotateScale) {
    const LabState s = with_scale({2, 3, 4});
    const glm::vec3 p{1, 1, 1};
    const glm::vec3 by_hand = glm::vec3(translation_matrix(s) * (rotation_matrix(s) * glm::vec4(p * s.scale, 1.0f)));
    const glm::vec3 by_model = glm::vec3(model_matrix(s) * glm::vec4(p, 1.0f));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(by_hand[i], by_model[i], 1e-5f);
    // Rotation about x comes first: rotate 90 about x then 90 about z takes y to z then stays z.
    LabState r;
    r.rotate = {90, 0, 90};
    const glm::vec3 y = glm::vec3(rotation_matrix(r) * glm::vec4(0, 1, 0, 0));
    EXPECT_NEAR(y.z, 1.0f, 1e-6f);
}

TEST(Transforms, InverseTransposeKeepsNormalsPerpendicularUnderNonuniformScale) {
    const glm::mat3 m = glm::mat3(model_matrix(with_scale({3, 1, 0.5f})));
    // A tangent t and normal n of the unit sphere at p; after M, the true normal is perpendicular to M t.
    const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 1)), t = glm::normalize(glm::vec3(1, -1, 0));
    const glm::vec3 mapped_tangent = m * t;
    const glm::vec3 correct = normal_matrix(m, NormalTransform::InverseTranspose).matrix * n;
    const glm::vec3 wrong = normal_matrix(m, NormalTransform::Model).matrix * n;
    EXPECT_NEAR(glm::dot(glm::normalize(correct), glm::normalize(mapped_tangent)), 0.0f, 1e-5f);
    EXPECT_GT(std::abs(glm::dot(glm::normalize(wrong), glm::normalize(mapped_tangent))), 0.3f);
    EXPECT_FALSE(normal_matrix(m, NormalTransform::InverseTranspose).fell_back_to_cofactor);
}

TEST(Transforms, ForTRSTheNormalMatrixIsRTimesSInverse) {
    const LabState s = with_scale({2, 5, 0.25f});
    const glm::mat3 expected = glm::mat3(rotation_matrix(s)) * glm::mat3(glm::scale(glm::mat4(1.0f), 1.0f / s.scale));
    const glm::mat3 got = normal_matrix(glm::mat3(model_matrix(s)), NormalTransform::InverseTranspose).matrix;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(got[c][r], expected[c][r], 1e-5f);
}

TEST(Transforms, CofactorHasTheDirectionOfInverseTransposeAndFlipsWhenMirrored) {
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    const glm::mat3 m = glm::mat3(model_matrix(with_scale({2, 0.5f, 3})));
    expect_parallel(cofactor(m) * n, glm::transpose(glm::inverse(m)) * n);
    const glm::mat3 mirrored = glm::mat3(model_matrix(with_scale({-2, 0.5f, 3})));
    EXPECT_LT(glm::determinant(mirrored), 0.0f);
    expect_parallel(cofactor(mirrored) * n, glm::transpose(glm::inverse(mirrored)) * n, -1.0f);
    // cof(A) = det(A) A^-T exactly.
    const glm::mat3 expected = glm::determinant(m) * glm::transpose(glm::inverse(m));
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(cofactor(m)[c][r], expected[c][r], 1e-4f);
}

TEST(Transforms, ZeroScaleIsSingularAndFallsBackToTheCofactor) {
    const glm::mat3 flat = glm::mat3(model_matrix(with_scale({1, 1, 0})));
    EXPECT_TRUE(is_singular(flat));
    const NormalMatrix n = normal_matrix(flat, NormalTransform::InverseTranspose);
    EXPECT_TRUE(n.fell_back_to_cofactor);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isfinite(n.matrix[c][r]));
    // Every normal of the flattened sphere becomes the flattened axis (up to sign), or zero on its rim.
    const glm::vec3 axis = glm::mat3(rotation_matrix(with_scale({1, 1, 0}))) * glm::vec3(0, 0, 1);
    expect_parallel(n.matrix * glm::normalize(glm::vec3(0.2f, 0.3f, 0.9f)), axis);
    EXPECT_FALSE(is_singular(glm::mat3(model_matrix(with_scale({1e-3f, 1e-3f, 1e-3f})))));
}

// The field of view spans the shorter side: a tall view (wide panels) sees as far sideways as a
// wide view sees up and down.
TEST(Transforms, TheFieldOfViewSpansTheShorterSide) {
    Camera camera;
    camera.fov = 60.0f;
    const float t = std::tan(glm::radians(30.0f));
    const glm::mat4 wide = projection_matrix(camera, 2.0f), tall = projection_matrix(camera, 0.5f);
    EXPECT_NEAR(wide[1][1], 1.0f / t, 1e-5f);  // vertical: the shorter side
    EXPECT_NEAR(wide[0][0], 1.0f / (2.0f * t), 1e-5f);
    EXPECT_NEAR(tall[0][0], 1.0f / t, 1e-5f);  // horizontal: now the shorter side
    EXPECT_NEAR(tall[1][1], 1.0f / (2.0f * t), 1e-5f);
}
