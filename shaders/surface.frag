#version 330 core
// Colours the lit surface: the flat or Gouraud colour as it comes, or Phong shading per pixel;
// with HEATMAP defined, the angle between the normal in use and the correct one instead.
// A line ending in //@NAME is tagged surface.frag:NAME (app/core/code_tags.h).
#include "lighting.glsl"

#if SHADING == SHADING_FLAT
flat in vec3 v_color;
#elif SHADING == SHADING_GOURAUD
in vec3 v_color;
#else
in vec3 v_position;
in vec3 v_normal;
uniform bool u_renormalize;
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
#if SHADING == SHADING_PHONG
    vec3 n = u_renormalize
        ? safe_normalize(v_normal)  //@renormalize
        : v_normal;                 //@no_renormalize
    vec3 color = lighting(n, v_position, view_vector(v_position));
#else
    vec3 color = v_color;
#endif
    frag_color = vec4(color, 1.0);
}
#endif
