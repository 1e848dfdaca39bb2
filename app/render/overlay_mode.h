// How overlay.frag colours a solid overlay (its u_mode). The shaders see these values through the
// OVERLAY_MODE_* defines of render/shader_defines.h, never as numbers of their own.
#pragma once

namespace shadelab {

enum class OverlayMode {
    Headlight,  // the arrows: lit by a light at the eye
    Emissive,   // the light marker: its own colour, barely shaded
    Halo,       // the marker's halo: a soft ring, blended
    Outline,    // the back faces of a solid pushed out on screen, in one flat colour
};

}  // namespace shadelab
