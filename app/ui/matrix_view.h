// The panel's normal transform section: the choice of transform, M (upper 3×3), M⁻ᵀ and cof(M)
// as small aligned grids with det M, the matrix the chosen space actually uses (in eye and clip
// space one made from VM or PVM, not from M), and what changes when M is singular (M⁻ᵀ does not
// exist) or mirrors (cof(M) points the other way).
#pragma once
#include "core/lab_state.h"
#include "ui/frame_info.h"
#include "ui/imgui_session.h"
#include "ui/ui_state.h"

#include <array>
#include <string>

namespace shadelab {

// A 3×3 matrix's rows as text: 3 decimals, columns right-aligned (what matrix_grid draws).
std::array<std::string, 3> matrix_rows(const glm::mat3& m);

// A 3×3 matrix as a bracketed grid (mono font, 3 decimals, columns aligned), its name on the
// left and an optional remark (e.g. "in use") on the right.
void matrix_grid(const char* name, const glm::mat3& m, const UiFonts& fonts, const char* remark = nullptr);

void draw_normal_transform(LabState& state, PanelState& panel, const FrameInfo& info, const UiFonts& fonts);

}  // namespace shadelab
