#pragma once
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "ui/file_request.h"

namespace fsot::studio {

// The desktop's file dialog, as nanogui and tev use it on Linux: zenity (GNOME and most
// desktops) or kdialog (KDE), run as a child process whose output is the chosen path.
enum class DialogTool { None, Zenity, Kdialog };

// The tool to use for `--file-dialog` `mode` (auto, native, builtin): kdialog first on KDE,
// else zenity, else kdialog; None when there is none (or for builtin).
DialogTool find_dialog_tool(const std::string& mode);
const char* to_string(DialogTool tool);

// The tool's command line for a request starting at `start` (a folder, or the suggested
// file's path for a save).
std::vector<std::string> dialog_command(DialogTool tool, const ui::FileRequest& request,
                                        const std::string& start);

// One running dialog. The UI keeps drawing meanwhile: poll() each frame.
class NativeFileDialog {
  public:
    // Starts `argv`; throws an Error when it cannot.
    explicit NativeFileDialog(const std::vector<std::string>& argv);
    ~NativeFileDialog();  // closes a dialog still open
    NativeFileDialog(const NativeFileDialog&) = delete;
    NativeFileDialog& operator=(const NativeFileDialog&) = delete;

    // Nothing while the dialog is open; then the chosen path, or "" when it was cancelled.
    std::optional<std::string> poll();

  private:
    pid_t pid_ = -1;
    int out_ = -1;  // the read end of the tool's stdout
    std::string output_;
};

}  // namespace fsot::studio
