// The lab state: every parameter a user, a lesson, the command line or a test can set.
// The table of parameters (names, types, ranges, defaults, meanings) lives in params.h;
// this struct only holds the values.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <string>

namespace shadelab {

enum class Shading { Flat, Gouraud, Phong };
enum class Lighting { Phong, BlinnPhong };
enum class Viewer { Infinite, Local };
enum class Space { Object, World, Eye, Clip, Tangent };
enum class NormalTransform { InverseTranspose, Model, Cofactor };
enum class LightAttach { World, Object, Camera };
enum class LightType { Point, Directional };

// A point light sits at position; a directional light is infinitely far away in the direction
// position points to (the homogeneous point (position, 0)), so l is the same at every point.
struct Light {
    LightType type = LightType::Point;
    // In the frame given by attach (directional: towards the light). Up, to the right and 1 in front
    // of the default eye plane (z = 3): its clip-space w is 1, not the degenerate 0 of a light on the
    // eye plane.
    glm::vec3 position{2.0f, 2.5f, 2.0f};
    LightAttach attach = LightAttach::World;
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    bool operator==(const Light&) const = default;
};

constexpr int kMaxLights = 4;

// The first light is the lab's one light of old; the others wait, placed around the model and
// tinted so that their highlights can be told apart, until `lights` lets them shine.
constexpr std::array<Light, kMaxLights> kDefaultLights{{
    {LightType::Point, {2.0f, 2.5f, 2.0f}, LightAttach::World, {1.0f, 1.0f, 1.0f}},
    {LightType::Point, {-3.0f, 1.0f, 2.0f}, LightAttach::World, {0.35f, 0.55f, 1.0f}},
    {LightType::Point, {0.5f, -3.0f, 2.0f}, LightAttach::World, {1.0f, 0.6f, 0.25f}},
    {LightType::Point, {0.0f, 2.0f, -3.0f}, LightAttach::World, {0.5f, 1.0f, 0.5f}},
}};

struct Material {
    glm::vec3 color{0.85f, 0.35f, 0.25f};
    float ka = 0.1f;
    float kd = 0.7f;
    float ks = 0.5f;
    bool operator==(const Material&) const = default;
};

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov = 45.0f;  // degrees, across the shorter side of the view (vertical when landscape)
    float near = 0.1f;
    float far = 100.0f;
    bool operator==(const Camera&) const = default;
};

// What is drawn over the lit surface (none of it with `render --plain`).
struct Overlays {
    bool gizmos = true;          // n, l, v, r, h arrows at the pick, with labels and legend
    bool tangent_frame = false;  // with them, T, B, N at the pick (a mesh with texture coordinates)
    bool normals = false;        // hedgehog of the normals in use (and the correct ones if they differ)
    bool view_vectors = false;   // hedgehog of v: parallel (infinite viewer) or converging (local)
    bool heatmap = false;        // per pixel, the angle between the normal in use and the correct one
    bool lobe_plot = false;      // specular factor against angle, Phong and Blinn-Phong
    bool observer = false;       // look from the side: lighting keeps camera.eye, which is drawn
    bool code = false;           // the code pane beside the panel (ui/code_pane.h): the GLSL and C++ that run
    bool operator==(const Overlays&) const = default;
};

// The classic mistakes, each a switch that shows what goes wrong.
struct Mistakes {
    bool unnormalized_halfway = false;  // h = (l + v) / 2 instead of normalised
    bool no_renormalize = false;        // normal used as the normal matrix and the interpolation leave it
    bool map_without_tbn = false;       // the normal map's normal used as if it were in the lighting space
    bool operator==(const Mistakes&) const = default;
};

// A normal map (core/normal_map.h): per pixel, the normal in the tangent frame (T, B, N) of the
// surface, read from an image at the texture coordinates (u, v) times tiling; strength scales its
// tilt (x and y) before it is made unit again: 0 gives the mesh's own normal, 1 the map as it is.
struct NormalMapSettings {
    std::string source = "none";  // none, a built-in map (bumps, bricks, waves) or a path to a PNG
    float strength = 1.0f;
    float tiling = 4.0f;  // how many times the map repeats across the texture's unit square
    bool operator==(const NormalMapSettings&) const = default;
};

// A picked point, kept in object coordinates so it stays glued to the surface.
struct Pick {
    bool active = false;
    glm::vec3 position{0.0f};
    bool operator==(const Pick&) const = default;
};

// The compare view (core/compare.h): the view is split at a divider, and its two halves differ in
// one parameter. The right half is the state as it is; the left half takes that parameter from
// CompareView::left (with Lighting, both exponents too: "Phong, and Blinn-Phong with a higher
// exponent").
enum class Compare { Off, Shading, Lighting, Viewer, Space, NormalTransform, Exponent, BlinnExponent, Ka, Kd, Ks };

// The left half's own values, one for each parameter it can differ in; each default differs from
// the state's, except the normal transform: M⁻ᵀ, beside whatever the state chose.
struct CompareSide {
    Shading shading = Shading::Gouraud;
    Lighting lighting = Lighting::BlinnPhong;
    float exponent = 8.0f;
    float blinn_exponent = 32.0f;
    Viewer viewer = Viewer::Infinite;
    Space space = Space::Clip;
    NormalTransform normal_transform = NormalTransform::InverseTranspose;  // the correct one: the split view of old
    float ka = 0.3f;
    float kd = 0.35f;
    float ks = 1.0f;
    bool operator==(const CompareSide&) const = default;
};

struct CompareView {
    Compare what = Compare::Off;
    float divider = 0.5f;  // where the halves meet, 0 (left edge) .. 1 (right edge) of the camera's picture
    CompareSide left;
    // With what = Shading: three bands instead of two halves, flat, Gouraud and Phong from the left,
    // meeting at the thirds of the camera's picture (the state's shading, compare.left.shading and the
    // divider are not used). Valid with what = Shading or Off only (validate).
    bool three = false;
    bool operator==(const CompareView&) const = default;
};

struct LabState {
    Shading shading = Shading::Phong;
    Lighting lighting = Lighting::Phong;
    float exponent = 32.0f;         // alpha, Phong
    float blinn_exponent = 128.0f;  // alpha', Blinn-Phong (about 4 alpha for the same highlight)
    bool blinn_match = false;       // keep alpha' = 4 alpha (blinn_exponent is then ignored)
    Viewer viewer = Viewer::Local;
    Space space = Space::Eye;
    NormalTransform normal_transform = NormalTransform::InverseTranspose;

    glm::vec3 scale{1.0f, 1.0f, 1.0f};
    glm::vec3 rotate{0.0f, 0.0f, 0.0f};  // degrees about x, then y, then z
    glm::vec3 translate{0.0f, 0.0f, 0.0f};

    std::string mesh = "sphere";  // a built-in name or a path to an .obj file
    int tessellation = 64;

    int light_count = 1;     // lights[0 .. light_count - 1] shine
    int selected_light = 1;  // 1-based: the light whose l, r, h the gizmos and the readout show
    std::array<Light, kMaxLights> lights = kDefaultLights;
    Material material;
    NormalMapSettings normal_map;
    Camera camera;
    glm::vec3 background{0.12f, 0.13f, 0.15f};

    Pick pick;
    Overlays show;
    CompareView compare;
    Mistakes mistake;

    bool operator==(const LabState&) const = default;
};

}  // namespace shadelab
