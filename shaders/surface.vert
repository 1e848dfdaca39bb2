#version 330 core
// The lit surface. Flat and Gouraud light here, per triangle or per vertex; Phong shading hands
// the position and the (unnormalised) normal in the lighting space on to the fragment stage.
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;      // object coordinates
layout(location = 1) in vec3 a_normal;        // vertex normal
layout(location = 2) in vec3 a_face_normal;   // normal of this vertex's triangle
layout(location = 3) in vec3 a_centroid;      // centre of this vertex's triangle

uniform mat4 u_model_view_projection;
uniform int u_shading;

out vec3 v_position;             // lighting space
out vec3 v_normal;               // lighting space, interpolated as is
out vec3 v_gouraud_color;
flat out vec3 v_flat_color;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_position = to_space(a_position);
    v_normal = u_normal_to_space * a_normal;
    v_gouraud_color = u_shading == SHADING_GOURAUD ? light_point(v_position, v_normal) : vec3(0.0);
    v_flat_color = u_shading == SHADING_FLAT
        ? light_point(to_space(a_centroid), u_normal_to_space * a_face_normal) : vec3(0.0);
}
