#pragma once
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/scene.h"

namespace fsot::ui {

// Panels never change the document or the optimizer themselves: they push commands, which
// the app carries out after the UI pass (validating scene edits exactly as the loader does).
// That keeps the data flow one way: scene -> optimizer -> points -> analysis -> views.

enum class TransportAction { Play, Pause, TogglePlay, Step, Reset, Reseed };
struct Transport {
    TransportAction action;
};
struct SetStepBudget {
    double milliseconds;
};

// A new version of the whole scene. Consecutive edits that carry the same non-empty gesture
// (one drag of a control point, one slider drag) make a single undo entry.
struct EditScene {
    Scene scene;
    std::string what;     // "move control point", shown in the undo menu
    std::string gesture;  // "" = its own undo entry
};
struct Undo {};
struct Redo {};

struct LoadPreset {
    std::string name;
};
struct OpenScene {
    std::string path;
};
struct SaveScene {
    std::string path;
};  // empty: the current file (or the default path)
struct ExportPoints {
    std::string path;
};  // format from the extension
struct ExportSpectrum {
    int panel_id;
    std::string path;
};  // .png image or .csv radial average
struct SaveScreenshot {
    std::string path;
};
struct SetTargetImage {
    int class_index;
    std::string path;
};  // checked by loading it
struct Quit {};

using Command =
    std::variant<Transport, SetStepBudget, EditScene, Undo, Redo, LoadPreset, OpenScene, SaveScene,
                 ExportPoints, ExportSpectrum, SaveScreenshot, SetTargetImage, Quit>;

class CommandQueue {
  public:
    void push(Command command) { commands_.push_back(std::move(command)); }
    std::vector<Command> take() { return std::exchange(commands_, {}); }
    bool empty() const { return commands_.empty(); }

  private:
    std::vector<Command> commands_;
};

}  // namespace fsot::ui
