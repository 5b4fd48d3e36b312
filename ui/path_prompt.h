#pragma once
#include <functional>
#include <string>

#include "ui/commands.h"

namespace fsot::ui {

// A small modal asking for a file path (ImGui has no file dialog; scenes and images can also
// be dropped on the window). `make` turns the confirmed path into the command to run.
struct PathPrompt {
    std::string title;
    std::string path;
    std::string hint;
    std::function<Command(const std::string&)> make;
    bool open_requested = false;
};

void request_path(PathPrompt& prompt, std::string title, std::string initial_path, std::string hint,
                  std::function<Command(const std::string&)> make);
// Draws the modal while it is open; pushes the command when the user confirms.
void draw_path_prompt(PathPrompt& prompt, CommandQueue& commands);

}  // namespace fsot::ui
