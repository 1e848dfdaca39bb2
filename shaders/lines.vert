#version 330 core
// Overlay lines (normal hedgehogs) with real width: each segment is one instance of a quad whose
// corners are pushed u_width / 2 pixels to either side of the projected segment, and as far
// beyond its ends (square caps). One colour per segment.
layout(location = 0) in vec2 a_corner;   // x: 0 at the start, 1 at the end; y: -1 or 1 across
layout(location = 1) in vec3 a_from;     // per instance: the segment in world coordinates
layout(location = 2) in vec3 a_to;
layout(location = 3) in vec3 a_color;

uniform mat4 u_view_projection;
uniform vec2 u_viewport_size;   // pixels
uniform float u_width;          // pixels

out vec3 v_color;

const float NEAREST_W = 1e-4;   // an end behind the eye is moved along the segment to just in front

void main() {
    vec4 from = u_view_projection * vec4(a_from, 1.0);
    vec4 to = u_view_projection * vec4(a_to, 1.0);
    if (from.w < NEAREST_W) from = mix(from, to, (NEAREST_W - from.w) / (to.w - from.w));
    if (to.w < NEAREST_W) to = mix(to, from, (NEAREST_W - to.w) / (from.w - to.w));
    vec2 half_viewport = 0.5 * u_viewport_size;
    vec2 along = to.xy / to.w * half_viewport - from.xy / from.w * half_viewport;   // in pixels
    float length_in_pixels = length(along);
    vec2 direction = length_in_pixels > 1e-4 ? along / length_in_pixels : vec2(1.0, 0.0);
    vec2 across = vec2(-direction.y, direction.x);
    vec4 position = mix(from, to, a_corner.x);   // clip space is linear along the segment
    vec2 offset = 0.5 * u_width * (a_corner.y * across + (2.0 * a_corner.x - 1.0) * direction);
    position.xy += offset / half_viewport * position.w;
    v_color = a_color;
    gl_Position = position;
}
