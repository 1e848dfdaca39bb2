#include "core/undo_history.h"

namespace shadelab {

namespace {

// The state becomes the newest of from, and goes onto to (whence the opposite move brings it back).
bool move_step(std::vector<LabState>& from, std::vector<LabState>& to, LabState& state) {
    if (from.empty()) return false;
    to.push_back(state);
    state = from.back();
    from.pop_back();
    return true;
}

}  // namespace

void UndoHistory::record(const LabState& state, bool changing) {
    if (!recorded_) {
        recorded_ = state;
        return;
    }
    if (changing || state == *recorded_) return;
    undo_.push_back(*recorded_);
    if (undo_.size() > kMaxUndoSteps) undo_.erase(undo_.begin());
    redo_.clear();
    recorded_ = state;
}

bool UndoHistory::undo(LabState& state) {
    record(state);
    if (!move_step(undo_, redo_, state)) return false;
    recorded_ = state;
    return true;
}

bool UndoHistory::redo(LabState& state) {
    record(state);
    if (!move_step(redo_, undo_, state)) return false;
    recorded_ = state;
    return true;
}

}  // namespace shadelab
