// The lighting equation of app/README.md, term by term the same as app/core/lighting.cpp, and the
// lighting space of app/core/spaces.h. Included by surface.vert and surface.frag.
//
//   colour = sum over the lights i of  ka C Li + kd max(0, n.li) C Li + [n.li > 0] ks Si Li,  clamped to [0,1]
//   Si = max(0, ri.v)^alpha (Phong, ri = 2(n.li)n - li)   or   max(0, n.hi)^alpha' (Blinn-Phong)

// SHADING_* and LIGHTING_* (the enums of app/core/lab_state.h) and MAX_LIGHTS are defined by the
// shader loader (app/render/shader_defines.h), before this file; by the renderer for each program
// variant (app/render/renderer.h, SurfaceVariant): LIGHTS, the number of lights that shine (a
// constant loop bound, so the compiler can unroll the loop, and one light runs the same code as
// before there were several), and the lab's switches, LIGHTING (the model), NORMALIZE_HALFWAY,
// DIVIDE_BY_W and LOCAL_VIEWER, each true or false. Both sides of each switch's ?: stay in the text,
// so the code pane shows the one taken and the one not, but the compiler drops the side not taken:
// llvmpipe no longer computes both per pixel and selects, as it did while they were uniforms.
//
// A line ending in //@NAME is tagged lighting.glsl:NAME (app/core/code_tags.h): the code pane
// highlights the branches the state takes, and a lesson step can point at the lines.

uniform float u_exponent;            // alpha or alpha', whichever the model uses
uniform vec3 u_material_color;
uniform float u_ka;
uniform float u_kd;
uniform float u_ks;

uniform mat4 u_point_to_space;       // object coordinates -> lighting space
uniform mat3 u_normal_to_space;      // inverse-transpose, model or cofactor
uniform vec3 u_eye;                  // in the lighting space
uniform vec3 u_view_dir;             // v of the infinite viewer
uniform vec4 u_light_position[MAX_LIGHTS];  // in the lighting space: w = 1 a point, w = 0 a direction
uniform vec3 u_light_color[MAX_LIGHTS];

vec3 safe_normalize(vec3 v) {
    float len = length(v);
    return len > 1e-12 ? v / len : vec3(0.0);
}

vec3 to_space(vec3 object_point) {
    vec4 p = u_point_to_space * vec4(object_point, 1.0);
    if (!DIVIDE_BY_W) return p.xyz;                                 //@no_divide_by_w
    float w = abs(p.w) < 1e-6 ? (p.w < 0.0 ? -1e-6 : 1e-6) : p.w;  //@divide_by_w
    return p.xyz / w;                                               //@divide_by_w
}

// L - w p: towards a point light (w = 1), the direction itself for a directional one (w = 0).
vec3 light_vector(int i, vec3 p) { return safe_normalize(u_light_position[i].xyz - u_light_position[i].w * p); }

vec3 view_vector(vec3 p) {
    return LOCAL_VIEWER
        ? safe_normalize(u_eye - p)  //@local_viewer
        : u_view_dir;                //@infinite_viewer
}

// One light's ambient + diffuse + specular, not clamped: the lights add up first.
vec3 light_share(vec3 n, vec3 l, vec3 v, vec3 light_color) {
    float n_dot_l = dot(n, l);
    vec3 r = 2.0 * n_dot_l * n - l;                   //@reflection
    vec3 h = NORMALIZE_HALFWAY  // false: the classic mistake h = (l + v) / 2
        ? safe_normalize(l + v)  //@halfway
        : 0.5 * (l + v);         //@halfway_mistake
    float base = LIGHTING == LIGHTING_PHONG
        ? dot(r, v)   //@phong
        : dot(n, h);  //@blinn_phong
    float specular_factor = pow(max(0.0, base), u_exponent);

    vec3 lit = u_material_color * light_color;
    vec3 ambient = u_ka * lit;                                                          //@ambient
    vec3 diffuse = u_kd * max(0.0, n_dot_l) * lit;                                      //@diffuse
    vec3 specular = n_dot_l > 0.0 ? u_ks * specular_factor * light_color : vec3(0.0);  //@specular
    return ambient + diffuse + specular;
}

// Every light at the point p of the space, with the unit normal n and the view vector v.
vec3 lighting(vec3 n, vec3 p, vec3 v) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < LIGHTS; ++i) sum += light_share(n, light_vector(i, p), v, u_light_color[i]);
    return clamp(sum, 0.0, 1.0);
}

// Lights a point of the space with a (not necessarily unit) normal.
vec3 light_point(vec3 p, vec3 normal) { return lighting(safe_normalize(normal), p, view_vector(p)); }
