#pragma once
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/scene.h"
#include "core/stipple_scene.h"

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

// These four replace the document (or end the app): with unsaved changes, the app asks
// first (save, discard or cancel) and carries them out only then.
struct NewScene {};
struct LoadPreset {
    std::string name;
};
struct OpenScene {
    std::string path;  // a scene (.json), or an image: a stippling scene of it
    // An example scene: opened as an unsaved copy, so that Save never writes over the
    // studio's own files.
    bool as_copy = false;
};
struct Quit {};

struct SaveScene {
    std::string path;           // empty: the current file, else --save-path, else ask
    bool then_pending = false;  // then carry out what the unsaved-changes prompt held back
};
enum class UnsavedChoice { Save, Discard, Cancel };
struct ResolveUnsaved {
    UnsavedChoice choice;
};
struct ClearRecent {};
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
// A stippling scene made again from new settings (core/stipple_scene.h): the generator's
// classes and targets replace the scene's, and the points start again from the density.
struct Restipple {
    StippleSettings settings;
    std::string what;     // "stippling colours"
    std::string gesture;  // "" = its own undo entry
};
struct LoadPoints {
    std::string path;  // a point file (.txt, .csv, .npy, .bin): the optimizer goes on from it
};

using Command = std::variant<Transport, SetStepBudget, EditScene, Undo, Redo, NewScene, LoadPreset,
                             OpenScene, Quit, SaveScene, ResolveUnsaved, ClearRecent, ExportPoints,
                             ExportSpectrum, SaveScreenshot, SetTargetImage, Restipple, LoadPoints>;

class CommandQueue {
  public:
    void push(Command command) { commands_.push_back(std::move(command)); }
    std::vector<Command> take() { return std::exchange(commands_, {}); }
    bool empty() const { return commands_.empty(); }

  private:
    std::vector<Command> commands_;
};

}  // namespace fsot::ui
