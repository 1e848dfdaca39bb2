// What the panel's lobe plot relies on, checked against the lighting equation itself: in the
// plane of incidence ∠(n,h) is half of ∠(r,v), so Blinn-Phong's (n·h)^α' is cos^α'(θ/2) with
// θ = ∠(r,v); off that plane the two angles part; and α' = 4α gives about Phong's lobe.
#include "core/lighting.h"
#include "core/lobe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace shadelab;

namespace {

const glm::vec3 kN{0.0f, 0.0f, 1.0f};

// A unit vector in the xz-plane (the plane of incidence), at angle degrees from n towards +x.
glm::vec3 in_plane(float degrees) {
    const float a = glm::radians(degrees);
    return {std::sin(a), 0.0f, std::cos(a)};
}

float angle(glm::vec3 a, glm::vec3 b) { return glm::degrees(std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f))); }

LightingTerms light(Lighting model, float exponent, glm::vec3 l, glm::vec3 v) {
    LightingInputs in;
    in.model = model;
    in.exponent = exponent;
    return evaluate_lighting(in, glm::vec3(1.0f), kN, l, v);
}

}  // namespace

TEST(Lobe, InThePlaneOfIncidenceTheHalfwayAngleIsHalfTheReflectionAngle) {
    for (const float light_angle : {-60.0f, -20.0f, 10.0f, 45.0f})
        for (const float view_angle : {-70.0f, -30.0f, 0.0f, 25.0f, 80.0f}) {
            const LightingTerms t = light(Lighting::Phong, 1.0f, in_plane(light_angle), in_plane(view_angle));
            EXPECT_NEAR(2.0f * angle(kN, t.h), angle(t.r, in_plane(view_angle)), 1e-2f)
                << "l at " << light_angle << "°, v at " << view_angle << "°";
        }
}

TEST(Lobe, OffThePlaneTheTwoAnglesPart) {
    // v tilted out of the plane of n and l: the plot's two markers then sit at different angles.
    const glm::vec3 l = in_plane(40.0f), v = glm::normalize(glm::vec3(-0.3f, 0.6f, 0.74f));
    const LightingTerms t = light(Lighting::Phong, 1.0f, l, v);
    EXPECT_GT(std::abs(2.0f * angle(kN, t.h) - angle(t.r, v)), 1.0f);
}

TEST(Lobe, FourTimesTheExponentGivesAboutPhongsLobe) {
    // ln cos^α θ and ln cos^4α (θ/2) agree to second order in θ: the curves nearly coincide.
    const float alpha = 32.0f;
    for (float theta = 0.0f; theta <= 90.0f; theta += 1.0f) {
        const glm::vec3 l = in_plane(30.0f), v = in_plane(theta - 30.0f);  // r at −30°, so ∠(r,v) = θ
        const float phong = light(Lighting::Phong, alpha, l, v).specular_factor;
        const float blinn = light(Lighting::BlinnPhong, 4.0f * alpha, l, v).specular_factor;
        EXPECT_NEAR(phong, std::pow(std::cos(glm::radians(theta)), alpha), 1e-4f) << "θ = " << theta;
        EXPECT_NEAR(blinn, std::pow(std::cos(glm::radians(theta / 2.0f)), 4.0f * alpha), 1e-4f) << "θ = " << theta;
        EXPECT_NEAR(phong, blinn, 0.01f) << "θ = " << theta;
    }
}

// The across-plane lobe of core/lobe.h against the lighting equation: n tilted from h by φ
// perpendicular to the plane of l and v (each ψ from h) gives r·v = 1 − 2cos²ψ sin²φ, and the
// plot's S(θ) is the Blinn-Phong S of that n.
TEST(Lobe, AcrossThePlaneTheFormulaIsTheLightingEquation) {
    for (const float psi : {10.0f, 32.0f, 40.0f, 60.0f})
        for (const float phi : {0.0f, 2.0f, 5.0f, 12.0f, 25.0f}) {
            const glm::vec3 l = in_plane(psi), v = in_plane(-psi);  // h = (0, 0, 1) = kN before the tilt
            const float p = glm::radians(phi);
            const glm::vec3 n{0.0f, std::sin(p), std::cos(p)};
            LightingInputs in;
            in.model = Lighting::BlinnPhong;
            in.exponent = 100.0f;
            const LightingTerms t = evaluate_lighting(in, glm::vec3(1.0f), n, l, v);
            const float c = std::cos(glm::radians(psi)), s = std::sin(p);
            EXPECT_NEAR(t.r_dot_v, 1.0f - 2.0f * c * c * s * s, 1e-5f);
            const auto across = blinn_lobe_across(angle(t.r, v), 100.0f, 2.0f * psi);
            ASSERT_TRUE(across);
            EXPECT_NEAR(*across, t.specular_factor, 2e-3f) << "ψ = " << psi << "°, φ = " << phi << "°";
            EXPECT_NEAR(blinn_lobe_in_plane(2.0f * phi, 100.0f), std::pow(std::cos(p), 100.0f), 1e-4f);
        }
    EXPECT_FALSE(blinn_lobe_across(80.0f, 100.0f, 150.0f)) << "sin 40° > cos 75°: no n reflects there";
}

// Across the plane θ ≈ 2cosψ·φ, so α′ = 4α·cos²ψ matches Phong's lobe there (to second order),
// while 4α, the in-plane match, makes Blinn-Phong's lobe narrower.
TEST(Lobe, AcrossThePlaneTheMatchingExponentIsFourAlphaCosSquaredPsi) {
    const float alpha = 32.0f, angle_l_v = 80.0f, c = std::cos(glm::radians(angle_l_v / 2.0f));
    for (float theta = 1.0f; theta <= 15.0f; theta += 1.0f) {
        EXPECT_NEAR(*blinn_lobe_across(theta, 4.0f * alpha * c * c, angle_l_v), phong_lobe(theta, alpha), 0.01f)
            << "θ = " << theta;
        EXPECT_LT(*blinn_lobe_across(theta, 4.0f * alpha, angle_l_v), phong_lobe(theta, alpha)) << "θ = " << theta;
    }
}
