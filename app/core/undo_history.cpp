#include "core/undo_history.h"

namespace shadelab {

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
    if (undo_.empty()) return false;
    redo_.push_back(state);
    state = undo_.back();
    undo_.pop_back();
    recorded_ = state;
    return true;
}

bool UndoHistory::redo(LabState& state) {
    record(state);
    if (redo_.empty()) return false;
    undo_.push_back(state);
    state = redo_.back();
    redo_.pop_back();
    recorded_ = state;
    return true;
}

}  // namespace shadelab
