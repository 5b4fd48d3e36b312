#pragma once
#include <string>

#include "ui/commands.h"
#include "ui/layout_probe.h"

namespace fsot::ui {

// "Save the changes to <scene> before <action>?": Save, Discard, Cancel. Opened by the app
// when a command would drop unsaved edits (quit, window close, Open, New, a preset).
struct UnsavedPromptState {
    bool open_requested = false;
    std::string scene;   // the document's file or name
    std::string action;  // "quitting", "opening camera.json", ...
};

void ask_unsaved(UnsavedPromptState& state, std::string scene, std::string action);
// Draws the prompt while it is open; its buttons push ResolveUnsaved.
void unsaved_prompt(UnsavedPromptState& state, CommandQueue& commands, LayoutProbe* probe);

}  // namespace fsot::ui
