#version 330 core
// The overlays' solids (arrows, the light marker and its halo): a unit shape placed by u_model.
layout(location = 0) in vec3 a_position;   // the unit shape's coordinates
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;   // inverse-transpose of u_model's upper 3x3
uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_local;   // the unit shape's xy (the halo's ring is drawn from it)

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_local = a_position.xy;
    gl_Position = u_view_projection * world;
}
