// The specular lobes against θ = ∠(r, v), as the panel plots them (app/README.md, "The lobes").
// With h the halfway vector, ψ = ½∠(l, v) (l and v each lie ψ from h) and φ = ∠(n, h):
//   Phong:        S = cos^α θ, whatever the direction in which n leaves h;
//   Blinn-Phong, n in the plane of l and v: θ = 2φ exactly, so S = cos^α′(θ/2);
//   Blinn-Phong, n tilted from h across that plane: r·v = 1 − 2 cos²ψ sin²φ, that is
//                sin φ = sin(θ/2)/cos ψ, so S = (1 − sin²(θ/2)/cos²ψ)^(α′/2).
// For small angles cos x ≈ e^(−x²/2): in the plane α′ = 4α matches Phong's lobe, across it
// α′ = 4α cos²ψ does (θ ≈ 2 cos ψ · φ).
#pragma once
#include <optional>

namespace shadelab {

float phong_lobe(float theta_degrees, float alpha);
float blinn_lobe_in_plane(float theta_degrees, float alpha_blinn);
// nullopt where no n across the plane reflects at θ (sin(θ/2) > cos ψ, or ∠(l, v) = 180°).
std::optional<float> blinn_lobe_across(float theta_degrees, float alpha_blinn, float angle_l_v_degrees);

}  // namespace shadelab
