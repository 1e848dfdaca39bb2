// Undo and redo over lab states (Ctrl+Z, Ctrl+Shift+Z in the window). The frame calls record()
// once it is over with the state as it is then; a change that spans frames (a slider or a mouse
// drag) is recorded when it ends, so it is one step, not one per frame.
#pragma once
#include "core/lab_state.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace shadelab {

inline constexpr std::size_t kMaxUndoSteps = 200;  // the oldest steps are forgotten beyond this

class UndoHistory {
public:
    // The state at the end of a frame. While a gesture is in progress (changing) nothing is taken;
    // the first call without it takes the whole gesture as one step from the state before it.
    void record(const LabState& state, bool changing = false);
    // Back to the state before the last step (true), or nothing to undo (false, state untouched).
    // A change not yet recorded is recorded first, so it is the one undone.
    bool undo(LabState& state);
    // The step undone last, done again; false when there is none (a new change forgets them).
    bool redo(LabState& state);

    std::size_t undo_steps() const { return undo_.size(); }
    std::size_t redo_steps() const { return redo_.size(); }

private:
    std::optional<LabState> recorded_;  // the state after the last step
    std::vector<LabState> undo_, redo_;
};

}  // namespace shadelab
