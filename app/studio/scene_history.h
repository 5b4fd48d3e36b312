#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/scene.h"

namespace fsot::studio {

// Undo and redo of scene edits: whole-scene snapshots (scenes are small). Consecutive edits
// that share a non-empty gesture (one drag, one slider pull) make a single entry.
class SceneHistory {
  public:
    // Records the scene as it was before an edit called `what`.
    void record(const Scene& before, const std::string& what, const std::string& gesture);
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    std::size_t undo_depth() const { return undo_.size(); }
    std::string undo_label() const { return undo_.empty() ? "" : undo_.back().what; }
    std::string redo_label() const { return redo_.empty() ? "" : redo_.back().what; }
    // The scene to go back (forward) to; `current` is kept for the opposite direction.
    Scene undo(const Scene& current);
    Scene redo(const Scene& current);
    void clear();

  private:
    struct Entry {
        Scene scene;
        std::string what;
    };
    static constexpr std::size_t kDepth = 256;
    std::vector<Entry> undo_, redo_;
    std::string last_gesture_;
};

}  // namespace fsot::studio
