#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "app/studio/scene_history.h"
#include "core/scene.h"

namespace fsot::studio {

// The scene being edited, its file and its undo history. Every change goes through `apply`,
// which validates exactly as a scene file is read (the scene is written to its JSON form and
// read back by the loader), so the studio can never hold a scene the CLI would refuse.
class SceneDocument {
  public:
    explicit SceneDocument(const Scene& scene, std::string path = "");

    const Scene& scene() const { return *scene_; }
    // An immutable copy other threads may keep (the optimizer and spectrum workers).
    std::shared_ptr<const Scene> shared_scene() const { return scene_; }
    // Increases with every change (edit, undo, redo, open).
    std::uint64_t revision() const { return revision_; }

    // Makes `edited` current after the loader's validation; throws an Error and changes
    // nothing when refused. An edit that changes nothing is ignored.
    void apply(const Scene& edited, const std::string& what, const std::string& gesture = "");
    // A scene from a file or a preset; undoable like an edit. `path` "" = not from a file.
    void replace(const Scene& scene, const std::string& what, const std::string& path);

    bool can_undo() const { return history_.can_undo(); }
    bool can_redo() const { return history_.can_redo(); }
    std::size_t undo_depth() const { return history_.undo_depth(); }
    std::string undo_label() const { return history_.undo_label(); }
    std::string redo_label() const { return history_.redo_label(); }
    void undo();
    void redo();

    // Writes the scene (same JSON as the CLI) to `path` and makes it the document's file.
    void save(const std::string& path);
    const std::string& path() const { return path_; }
    // Whether the scene differs from the one last saved or opened (an edit undone is not a
    // change); a scene from a preset is modified once edited.
    bool modified() const;

  private:
    void set(Scene scene);

    std::shared_ptr<const Scene> scene_;
    SceneHistory history_;
    std::string path_;
    std::uint64_t revision_ = 1;
    std::string saved_json_;  // the scene as last saved or opened
    mutable std::uint64_t compared_revision_ = 0;
    mutable bool modified_ = false;
};

}  // namespace fsot::studio
