#version 330 core
// The lit surface, one program per shading model (the renderer defines SHADING, and HEATMAP for
// the angle-error heatmap): flat and Gouraud light here, once per triangle or per vertex; Phong
// shading hands the position and the normal in the lighting space on to the fragment stage, and
// with NORMAL_MAP the texture coordinates and T, B, or with TANGENT_SPACE l and v in each vertex's
// T, B, N (app/core/shading.h). A line ending in //@NAME is tagged surface.vert:NAME
// (app/core/code_tags.h).
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;   // object coordinates
layout(location = 1) in vec3 a_normal;     // the vertex normal; for flat shading the face normal
layout(location = 2) in vec3 a_centroid;   // flat shading: the centre of this vertex's triangle
layout(location = 3) in vec2 a_texcoord;   // (u, v)
layout(location = 4) in vec4 a_tangent;    // (T, s): B = s n x T

uniform mat4 u_model_view_projection;

#if SHADING == SHADING_FLAT
flat out vec3 v_color;
#elif SHADING == SHADING_GOURAUD
out vec3 v_color;
#else
out vec3 v_position;          // lighting space
out vec3 v_normal;            // lighting space, interpolated as it is
#endif
#ifdef NORMAL_MAP
out vec2 v_texcoord;
#endif
#ifdef TANGENT_SPACE
out vec3 v_light_tangent[LIGHTS];  // l of each light, then v, in the vertex's T, B, N
out vec3 v_view_tangent;
#elif defined(NORMAL_MAP)
out vec3 v_tangent;           // T and B by the normal matrix, as the normal: the mapped normal
out vec3 v_bitangent;         // T m.x + B m.y + N m.z is a normal of the object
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
#ifdef NORMAL_MAP
    v_texcoord = a_texcoord;
#endif
#ifdef TANGENT_SPACE
    // The frame in eye space (app/core/shading.cpp, eye_tangent_frame), l and v moved into it.
    vec3 n = safe_normalize(u_normal_to_space * a_normal);
    vec3 t = mat3(u_point_to_space) * a_tangent.xyz;
    t = safe_normalize(t - dot(t, n) * n);
    mat3 to_tangent = transpose(mat3(t, a_tangent.w * cross(n, t), n));
    for (int i = 0; i < LIGHTS; ++i) v_light_tangent[i] = to_tangent * light_vector(i, v_position);
    v_view_tangent = to_tangent * view_vector(v_position);
#elif defined(NORMAL_MAP)
    v_tangent = u_normal_to_space * a_tangent.xyz;
    v_bitangent = u_normal_to_space * (a_tangent.w * cross(a_normal, a_tangent.xyz));
#endif
#ifdef HEATMAP
    v_heat_used = u_heat_used * a_normal;
    v_heat_correct = u_heat_correct * a_normal;
#endif
}
