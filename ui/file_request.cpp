#include "ui/file_request.h"

#include "ui/file_paths.h"

namespace fsot::ui {

FileRequest open_scene_request() {
    FileRequest r;
    r.title = "Open a scene, or an image to stipple";
    r.mode = FileRequest::Mode::Open;
    r.place = FileRequest::Place::Scene;
    r.filter_label = "Scenes and images";
    r.extensions = {".json"};
    r.extensions.insert(r.extensions.end(), image_extensions().begin(), image_extensions().end());
    r.make = [](const std::string& path) { return Command(OpenScene{path}); };
    return r;
}

FileRequest save_scene_request(const std::string& current_path, const std::string& scene_name,
                               bool then_pending) {
    FileRequest r;
    r.title = "Save the scene as";
    r.mode = FileRequest::Mode::Save;
    r.place = FileRequest::Place::Scene;
    if (!current_path.empty()) {
        r.folder = folder_of(current_path);
        r.name = current_path.substr(current_path.find_last_of('/') + 1);
    } else {
        r.name = (scene_name.empty() ? "scene" : scene_name) + ".json";
    }
    r.filter_label = "Scenes";
    r.extensions = {".json"};
    r.make = [then_pending](const std::string& path) {
        return Command(SaveScene{path, then_pending});
    };
    return r;
}

FileRequest target_image_request(int class_index, const std::string& class_name) {
    FileRequest r;
    r.title = "Target image for class '" + class_name + "'";
    r.mode = FileRequest::Mode::Open;
    r.place = FileRequest::Place::Image;
    r.filter_label = "Images";
    r.extensions = image_extensions();
    r.make = [class_index](const std::string& path) {
        return Command(SetTargetImage{class_index, path});
    };
    return r;
}

FileRequest export_points_request(const std::string& scene_name) {
    FileRequest r;
    r.title = "Export the points (.txt, .csv, .npy or .bin, from the extension)";
    r.mode = FileRequest::Mode::Save;
    r.place = FileRequest::Place::Export;
    r.name = (scene_name.empty() ? "points" : scene_name) + ".txt";
    r.filter_label = "Point files";
    r.extensions = {".txt", ".csv", ".npy", ".bin"};
    r.make = [](const std::string& path) { return Command(ExportPoints{path}); };
    return r;
}

}  // namespace fsot::ui
