#include "app/studio/scene_document.h"

#include "core/scene_json.h"

namespace fsot::studio {
namespace {

// The loader's path: JSON out, JSON in, with all of its checks (scene_from_json validates).
Scene checked(const Scene& scene) { return scene_from_json(scene_to_json(scene), scene.base_dir); }

}  // namespace

SceneDocument::SceneDocument(const Scene& scene, std::string path)
    : scene_(std::make_shared<const Scene>(checked(scene))),
      path_(std::move(path)),
      saved_json_(scene_to_json(*scene_).dump()) {}

bool SceneDocument::modified() const {
    if (compared_revision_ != revision_) {
        modified_ = scene_to_json(*scene_).dump() != saved_json_;
        compared_revision_ = revision_;
    }
    return modified_;
}

void SceneDocument::set(Scene scene) {
    scene_ = std::make_shared<const Scene>(std::move(scene));
    ++revision_;
}

void SceneDocument::apply(const Scene& edited, const std::string& what,
                          const std::string& gesture) {
    Scene next = checked(edited);
    if (scene_to_json(next) == scene_to_json(*scene_) && next.base_dir == scene_->base_dir) return;
    history_.record(*scene_, what, gesture);
    set(std::move(next));
}

void SceneDocument::replace(const Scene& scene, const std::string& what, const std::string& path) {
    Scene next = checked(scene);
    history_.record(*scene_, what, "");
    set(std::move(next));
    path_ = path;
    saved_json_ = scene_to_json(*scene_).dump();
    compared_revision_ = 0;  // compare again with what was saved
}

void SceneDocument::undo() {
    if (history_.can_undo()) set(history_.undo(*scene_));
}

void SceneDocument::redo() {
    if (history_.can_redo()) set(history_.redo(*scene_));
}

void SceneDocument::save(const std::string& path) {
    save_scene(*scene_, path);
    path_ = path;
    saved_json_ = scene_to_json(*scene_).dump();
    compared_revision_ = 0;  // compare again with what was saved
}

}  // namespace fsot::studio
