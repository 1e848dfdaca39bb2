#version 330 core
// Overlay colours, never the lab's lighting: a fixed headlight for the arrows, an emissive light
// marker, its halo (a soft ring around the marker), and the flat colour of outlines. Linear RGB,
// written as is.
const float HALO_RING = 0.7;     // ring radius, in the halo square's half-widths
const float HALO_WIDTH = 0.09;
const float HALO_ALPHA = 0.45;

uniform int u_mode;   // one of OVERLAY_MODE_* (app/render/overlay_mode.h), defined by the shader loader
uniform vec3 u_color;
uniform vec3 u_eye;

in vec3 v_world;
in vec3 v_normal;
in vec2 v_local;
out vec4 frag_color;

void main() {
    if (u_mode == OVERLAY_MODE_HALO) {
        float off_ring = (length(v_local) - HALO_RING) / HALO_WIDTH;
        float alpha = HALO_ALPHA * exp(-off_ring * off_ring);
        if (alpha < 1.0 / 255.0) discard;
        frag_color = vec4(u_color, alpha);
        return;
    }
    if (u_mode == OVERLAY_MODE_OUTLINE) {
        frag_color = vec4(u_color, 1.0);
        return;
    }
    float facing = abs(dot(normalize(v_normal), normalize(u_eye - v_world)));
    float shade = u_mode == OVERLAY_MODE_HEADLIGHT ? 0.35 + 0.65 * facing : 0.8 + 0.2 * facing;
    frag_color = vec4(u_color * shade, 1.0);
}
