#version 330 core
// The overlays' solids (arrows, the light marker and its halo): a unit shape placed by u_model.
// With u_outline_width > 0 each vertex is pushed that many pixels outwards on screen, along its
// normal's projection: drawn with front faces culled, that is the shape's outline.
layout(location = 0) in vec3 a_position;   // the unit shape's coordinates
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;   // inverse-transpose of u_model's upper 3x3
uniform mat4 u_view_projection;
uniform vec2 u_viewport_size;   // pixels
uniform float u_outline_width;  // pixels; 0: the shape itself

out vec3 v_world;
out vec3 v_normal;
out vec2 v_local;   // the unit shape's xy (the halo's ring is drawn from it)

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_local = a_position.xy;
    vec4 clip = u_view_projection * world;
    if (u_outline_width > 0.0) {
        // d(clip.xy / clip.w) along the normal, in pixels: the way the normal points on screen.
        vec4 normal_clip = u_view_projection * vec4(normalize(v_normal), 0.0);
        vec2 half_viewport = 0.5 * u_viewport_size;
        vec2 outwards = (normal_clip.xy * clip.w - clip.xy * normal_clip.w) * half_viewport;
        float pixels = length(outwards);
        if (pixels > 1e-8) clip.xy += outwards / pixels * u_outline_width / half_viewport * clip.w;
    }
    gl_Position = clip;
}
