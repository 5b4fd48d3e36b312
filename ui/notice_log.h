#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fsot::ui {

// Messages for the user: errors from any action (bad file, bad image, refused edit) and
// notes (which backend runs, what was saved). The status bar shows the latest; the log
// window lists them all. The app keeps running after every error.
struct Notice {
    enum class Level { Info, Warning, Error } level = Level::Info;
    std::string text;
    double time = 0;  // seconds since the app started
};

class NoticeLog {
  public:
    void add(Notice::Level level, std::string text, double time);
    const std::vector<Notice>& all() const { return notices_; }
    const Notice* latest() const { return notices_.empty() ? nullptr : &notices_.back(); }
    // What the status bar shows at time `now`: the latest notice, unless it is a note and an
    // error or warning came less than kHoldSeconds before `now` (the latest such): notes that
    // follow an error at once (which backend runs, the renderer) do not hide it. Null when empty.
    static constexpr double kHoldSeconds = 15;
    const Notice* on_status_bar(double now) const;
    std::uint64_t count() const { return total_; }  // increases with every notice
    std::uint64_t errors() const { return errors_; }

  private:
    std::vector<Notice> notices_;
    std::uint64_t total_ = 0, errors_ = 0;
};

}  // namespace fsot::ui
