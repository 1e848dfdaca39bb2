#version 330 core
// Colours the lit surface: the flat or Gouraud colour as it comes, or Phong shading per pixel;
// with HEATMAP defined, the angle between the normal in use and the correct one instead. With
// NORMAL_MAP the normal comes from the map; with TANGENT_SPACE l and v come in tangent coordinates.
// RENORMALIZE and MAP_WITHOUT_TBN are switches of the variant, true or false, as in lighting.glsl.
// A line ending in //@NAME is tagged surface.frag:NAME (app/core/code_tags.h).
#include "lighting.glsl"

#if SHADING == SHADING_FLAT
flat in vec3 v_color;
#elif SHADING == SHADING_GOURAUD
in vec3 v_color;
#else
in vec3 v_position;
in vec3 v_normal;
#endif
#ifdef NORMAL_MAP
in vec2 v_texcoord;
uniform sampler2D u_normal_map;  // bilinear, repeat: app/render/normal_map_texture.h
uniform float u_map_strength;
uniform float u_map_tiling;

// As app/core/normal_map.cpp's mapped_normal: the tilt scaled by the strength, made unit.
vec3 mapped_normal() {
    vec3 m = texture(u_normal_map, v_texcoord * u_map_tiling).xyz;
    return safe_normalize(vec3(m.xy * u_map_strength, m.z));
}
#endif
#ifdef TANGENT_SPACE
in vec3 v_light_tangent[LIGHTS];
in vec3 v_view_tangent;
#elif defined(NORMAL_MAP)
in vec3 v_tangent;
in vec3 v_bitangent;
#endif

out vec4 frag_color;

#ifdef HEATMAP
in vec3 v_heat_used;
in vec3 v_heat_correct;
uniform float u_heat_max_degrees;

// Viridis at five stops, as app/core/colormap.cpp.
vec3 heat_color(float t) {
    vec3 stops[5] = vec3[5](vec3(0.267, 0.005, 0.329), vec3(0.229, 0.322, 0.546), vec3(0.128, 0.567, 0.551),
                            vec3(0.369, 0.789, 0.383), vec3(0.993, 0.906, 0.144));
    float x = clamp(t, 0.0, 1.0) * 4.0;
    int i = min(int(x), 3);
    return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
    vec3 used = safe_normalize(v_heat_used), correct = safe_normalize(v_heat_correct);
    if (used == vec3(0.0) || correct == vec3(0.0)) {
        frag_color = vec4(0.35, 0.35, 0.35, 1.0);   // no normal to compare
        return;
    }
    float degrees_off = degrees(acos(clamp(dot(used, correct), -1.0, 1.0)));
    frag_color = vec4(heat_color(degrees_off / u_heat_max_degrees), 1.0);
}
#else
void main() {
#if SHADING == SHADING_PHONG && defined(TANGENT_SPACE)
#ifdef NORMAL_MAP
    vec3 n = mapped_normal();
#else
    vec3 n = vec3(0.0, 0.0, 1.0);
#endif
    vec3 v = safe_normalize(v_view_tangent);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < LIGHTS; ++i) sum += light_share(n, safe_normalize(v_light_tangent[i]), v, u_light_color[i]);
    vec3 color = clamp(sum, 0.0, 1.0);
#elif SHADING == SHADING_PHONG
#ifdef NORMAL_MAP
    vec3 m = mapped_normal();
    // MAP_WITHOUT_TBN, the classic mistake: the map's normal as if in the lighting space.
    vec3 normal = MAP_WITHOUT_TBN ? m : v_tangent * m.x + v_bitangent * m.y + v_normal * m.z;
#else
    vec3 normal = v_normal;
#endif
    vec3 n = RENORMALIZE
        ? safe_normalize(normal)  //@renormalize
        : normal;                 //@no_renormalize
    vec3 color = lighting(n, v_position, view_vector(v_position));
#else
    vec3 color = v_color;
#endif
    frag_color = vec4(color, 1.0);
}
#endif
