#include "app/studio/file_dialogs.h"

#include <filesystem>

#include "core/error.h"

namespace fsot::studio {

FileDialogs::FileDialogs(const std::string& mode) : tool_(find_dialog_tool(mode)) {}

void FileDialogs::start(const ui::FileRequest& request, const std::string& folder,
                        ui::FileBrowserState& browser, std::string* notice) {
    if (tool_ != DialogTool::None) {
        std::error_code ec;
        std::string start = std::filesystem::absolute(folder.empty() ? "." : folder, ec).string();
        if (!start.empty() && start.back() != '/') start += '/';
        if (request.mode == ui::FileRequest::Mode::Save) start += request.name;
        try {
            native_ = std::make_unique<NativeFileDialog>(dialog_command(tool_, request, start));
            request_ = request;
            return;
        } catch (const Error& e) {
            *notice = std::string(e.what()) + "; using the studio's own file dialog";
            tool_ = DialogTool::None;
        }
    }
    ui::open_file_browser(browser, request, folder);
}

std::optional<ui::Command> FileDialogs::poll() {
    if (!native_) return std::nullopt;
    std::optional<std::string> path = native_->poll();
    if (!path) return std::nullopt;
    native_.reset();
    if (path->empty() || !request_.make) return std::nullopt;  // cancelled
    return request_.make(*path);
}

}  // namespace fsot::studio
