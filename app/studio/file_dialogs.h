#pragma once
#include <memory>
#include <optional>
#include <string>

#include "app/studio/native_file_dialog.h"
#include "ui/commands.h"
#include "ui/file_browser.h"
#include "ui/file_request.h"

namespace fsot::studio {

// Answers the panels' file requests: with the desktop's dialog (zenity, kdialog) where
// there is one and --file-dialog allows it, else with the studio's own browser. A native
// dialog runs beside the studio, which keeps drawing; its answer comes through poll().
class FileDialogs {
  public:
    explicit FileDialogs(const std::string& mode);

    // Opens a dialog for `request` in `folder`. A native tool that cannot start is
    // reported in `notice` and the studio's own browser opens instead.
    void start(const ui::FileRequest& request, const std::string& folder,
               ui::FileBrowserState& browser, std::string* notice);
    // The command of a native dialog that just closed with a file chosen.
    std::optional<ui::Command> poll();
    bool waiting() const { return native_ != nullptr; }
    void cancel() { native_.reset(); }
    DialogTool tool() const { return tool_; }

  private:
    DialogTool tool_;
    std::unique_ptr<NativeFileDialog> native_;
    ui::FileRequest request_;
};

}  // namespace fsot::studio
