#pragma once
#include "ui/layout_probe.h"
#include "ui/notice_log.h"
#include "ui/run_status.h"

namespace fsot::ui {

struct StatusBarState {
    bool show_log = false;
};

// The bottom bar: the latest notice (errors in red, kept over the notes that follow them for
// NoticeLog::kHoldSeconds; click for the log) on the left, the
// iteration count, iterations per second, error and frame rate on the right.
// `now`: seconds since the app started (the notices' clock), for NoticeLog::on_status_bar.
void status_bar(StatusBarState& state, const NoticeLog& notices, const RunStatus& run, double now,
                LayoutProbe* probe);
// The full notice log, when opened from the status bar or the View menu.
void notice_window(StatusBarState& state, const NoticeLog& notices, LayoutProbe* probe);

}  // namespace fsot::ui
