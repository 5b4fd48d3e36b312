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

}  // namespace fsot::ui
