// Moving the camera with the mouse: orbit about the target, pan in the view plane, zoom along
// the view direction. Pure functions of the camera, so the window and scripted input agree.
#pragma once
#include "core/lab_state.h"

namespace shadelab {

// Turns the eye about the target: yaw about the world up (y), pitch about the camera's right
// axis, in degrees; pitch stops short of the poles so up never becomes parallel to the view.
Camera orbit(const Camera& camera, float yaw_degrees, float pitch_degrees);

// A camera beside and above the eye, looking at the scene and the eye together, so that what
// the eye cannot see of itself (v pointing at it, its position) shows. aspect is the view's
// width / height: a view narrower than 4:3 gets the observer further back, so the scene still fits.
Camera observer_camera(const Camera& eye, float aspect);

// The camera the picture is drawn from (aspect: the view's width / height): the eye, or its
// observer with show.observer.
Camera viewing_camera(const LabState& state, float aspect);

// Moves eye and target together by a fraction of the view height (dx to the right, dy up).
Camera pan(const Camera& camera, float dx, float dy);

// Scales the eye-target distance by factor (< 1 comes closer), kept within [0.2, 50].
Camera zoom(const Camera& camera, float factor);

}  // namespace shadelab
