// The panel's Files group: save and open a state file, the recent ones a click away, and the view
// as a lesson step, copied to the clipboard or appended to the open lesson.
#pragma once
#include "ui/ui_state.h"

namespace shadelab {

void file_group(LabState& state, UiState& ui);
// For the Mesh group: the OBJ files beside the open lesson and the recent ones, a click away.
void obj_file_choices(LabState& state, UiState& ui);

}  // namespace shadelab
