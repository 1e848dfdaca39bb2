#version 330 core
// Colours the lit surface: the flat or Gouraud colour as given, or Phong shading per pixel.
#include "lighting.glsl"

uniform int u_shading;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_gouraud_color;
flat in vec3 v_flat_color;

out vec4 frag_color;

void main() {
    vec3 color;
    if (u_shading == SHADING_FLAT) color = v_flat_color;
    else if (u_shading == SHADING_GOURAUD) color = v_gouraud_color;
    else color = light_point(v_position, v_normal);
    frag_color = vec4(color, 1.0);
}
