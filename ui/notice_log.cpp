#include "ui/notice_log.h"

namespace fsot::ui {
namespace {
constexpr std::size_t kKept = 200;  // older notices are dropped
}

void NoticeLog::add(Notice::Level level, std::string text, double time) {
    notices_.push_back({level, std::move(text), time});
    if (notices_.size() > kKept)
        notices_.erase(notices_.begin(), notices_.begin() + (notices_.size() - kKept));
    ++total_;
    if (level == Notice::Level::Error) ++errors_;
}

const Notice* NoticeLog::on_status_bar(double now) const {
    const Notice* last = latest();
    if (!last || last->level != Notice::Level::Info) return last;
    for (auto n = notices_.rbegin(); n != notices_.rend() && n->time >= now - kHoldSeconds; ++n)
        if (n->level != Notice::Level::Info) return &*n;
    return last;
}

}  // namespace fsot::ui
