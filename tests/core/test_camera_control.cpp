#include "core/camera_control.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(CameraControl, OrbitKeepsTheDistanceAndTurnsAboutUp) {
    const Camera c;  // eye (0,0,3) looking at the origin
    const Camera turned = orbit(c, 90.0f, 0.0f);
    EXPECT_NEAR(glm::length(turned.eye - turned.target), 3.0f, 1e-5f);
    EXPECT_NEAR(turned.eye.x, 3.0f, 1e-5f);
    EXPECT_NEAR(turned.eye.z, 0.0f, 1e-5f);
    const Camera raised = orbit(c, 0.0f, 30.0f);
    EXPECT_NEAR(raised.eye.y, 3.0f * std::sin(glm::radians(30.0f)), 1e-5f);
}

TEST(CameraControl, OrbitStopsBeforeThePole) {
    const Camera top = orbit(Camera{}, 0.0f, 200.0f);
    EXPECT_LT(top.eye.y / 3.0f, std::sin(glm::radians(85.1f)));
    EXPECT_GT(glm::length(glm::cross(glm::normalize(top.target - top.eye), top.up)), 0.05f);
}

TEST(CameraControl, PanMovesEyeAndTargetTogether) {
    const Camera moved = pan(Camera{}, 0.5f, 0.0f);
    EXPECT_GT(moved.target.x, 0.0f);
    EXPECT_NEAR(moved.eye.x, moved.target.x, 1e-6f);
    EXPECT_NEAR(moved.eye.z - moved.target.z, 3.0f, 1e-6f);
}

TEST(CameraControl, ZoomIsClamped) {
    EXPECT_NEAR(zoom(Camera{}, 0.5f).eye.z, 1.5f, 1e-6f);
    EXPECT_NEAR(zoom(Camera{}, 1e-3f).eye.z, 0.2f, 1e-6f);
    EXPECT_NEAR(zoom(Camera{}, 1e3f).eye.z, 50.0f, 1e-4f);
}

// The observer frames the eye beside the model for 4:3; a narrower view moves it back, so the
// scene still fits across, and a wider one changes nothing.
TEST(CameraControl, TheObserverStepsBackForANarrowView) {
    const Camera eye;
    const auto distance = [&](float aspect) {
        const Camera observer = observer_camera(eye, aspect);
        return glm::length(observer.eye - observer.target);
    };
    EXPECT_FLOAT_EQ(distance(16.0f / 9.0f), distance(4.0f / 3.0f));
    EXPECT_NEAR(distance(1.0f), distance(4.0f / 3.0f) * 4.0f / 3.0f, 1e-4f);
    EXPECT_NEAR(distance(0.5f), distance(1.0f), 1e-4f);  // below 1 the field of view spans the width
}
