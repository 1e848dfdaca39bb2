#version 330 core
// The lit surface, one program per shading model (the renderer defines SHADING, and HEATMAP for
// the angle-error heatmap): flat and Gouraud light here, once per triangle or per vertex; Phong
// shading hands the position and the normal in the lighting space on to the fragment stage.
// A line ending in //@NAME is tagged surface.vert:NAME (app/core/code_tags.h).
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;   // object coordinates
layout(location = 1) in vec3 a_normal;     // the vertex normal; for flat shading the face normal
layout(location = 2) in vec3 a_centroid;   // flat shading: the centre of this vertex's triangle

uniform mat4 u_model_view_projection;

#if SHADING == SHADING_FLAT
flat out vec3 v_color;
#elif SHADING == SHADING_GOURAUD
out vec3 v_color;
#else
out vec3 v_position;          // lighting space
out vec3 v_normal;            // lighting space, interpolated as it is
#endif

#ifdef HEATMAP
uniform mat3 u_heat_used;     // world normals as transformed by the chosen matrix
uniform mat3 u_heat_correct;  // and by the inverse transpose
out vec3 v_heat_used;
out vec3 v_heat_correct;
#endif

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
#if SHADING == SHADING_FLAT
    v_color = light_point(to_space(a_centroid), u_normal_to_space * a_normal);  //@normal_matrix
#elif SHADING == SHADING_GOURAUD
    v_color = light_point(to_space(a_position), u_normal_to_space * a_normal);  //@normal_matrix
#else
    v_position = to_space(a_position);
    // The normal goes on as transformed, the same vectors the CPU reference interpolates
    // (app/core/shading.cpp). surface.frag renormalises it per pixel, or, with the classic mistake,
    // lights with it as it comes: scaled by the normal matrix, shorter than that between the vertices.
    v_normal = u_normal_to_space * a_normal;  //@normal_matrix
#endif
#ifdef HEATMAP
    v_heat_used = u_heat_used * a_normal;
    v_heat_correct = u_heat_correct * a_normal;
#endif
}
