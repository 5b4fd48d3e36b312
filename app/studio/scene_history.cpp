#include "app/studio/scene_history.h"

namespace fsot::studio {

void SceneHistory::record(const Scene& before, const std::string& what,
                          const std::string& gesture) {
    redo_.clear();
    const bool continues = !gesture.empty() && gesture == last_gesture_ && !undo_.empty();
    last_gesture_ = gesture;
    if (continues) return;  // the entry made when the gesture began already holds `before`
    undo_.push_back({before, what});
    if (undo_.size() > kDepth) undo_.erase(undo_.begin());
}

Scene SceneHistory::undo(const Scene& current) {
    Entry e = std::move(undo_.back());
    undo_.pop_back();
    redo_.push_back({current, e.what});
    last_gesture_.clear();
    return std::move(e.scene);
}

Scene SceneHistory::redo(const Scene& current) {
    Entry e = std::move(redo_.back());
    redo_.pop_back();
    undo_.push_back({current, e.what});
    last_gesture_.clear();
    return std::move(e.scene);
}

void SceneHistory::clear() {
    undo_.clear();
    redo_.clear();
    last_gesture_.clear();
}

}  // namespace fsot::studio
