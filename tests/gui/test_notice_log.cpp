// The status bar's notice: an error is not hidden by the notes that follow it at once.
#include "tests/catch.h"
#include "ui/notice_log.h"

using fsot::ui::Notice;
using fsot::ui::NoticeLog;

TEST_CASE("the status bar keeps an error over the notes that follow it, for a while") {
    NoticeLog log;
    CHECK(log.on_status_bar(0) == nullptr);
    log.add(Notice::Level::Info, "OpenGL renderer: llvmpipe", 0.1);
    CHECK(log.on_status_bar(0.1)->text == "OpenGL renderer: llvmpipe");
    // a bad image at start-up, then the backend's note a moment later
    log.add(Notice::Level::Error, "cannot read image 'x.png': Not a PNG file", 0.2);
    log.add(Notice::Level::Info, "backend auto: built without CUDA, using the CPU", 0.5);
    CHECK(log.latest()->level == Notice::Level::Info);
    CHECK(log.on_status_bar(0.5)->text == "cannot read image 'x.png': Not a PNG file");
    CHECK(log.on_status_bar(0.2 + NoticeLog::kHoldSeconds - 0.1)->level == Notice::Level::Error);
    // later, the latest note shows
    CHECK(log.on_status_bar(0.2 + NoticeLog::kHoldSeconds + 0.1)->text ==
          "backend auto: built without CUDA, using the CPU");
    // a newer warning or error shows at once, whatever the time
    log.add(Notice::Level::Warning, "w", 30);
    log.add(Notice::Level::Error, "e", 31);
    CHECK(log.on_status_bar(31)->text == "e");
    log.add(Notice::Level::Info, "saved", 32);
    CHECK(log.on_status_bar(32)->text == "e");
}
