#include "app/studio/thread_priority.h"

#if defined(__linux__)
#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace fsot::studio {

void lower_thread_priority() {
#if defined(__linux__)
    // Linux keeps a nice value per thread: PRIO_PROCESS with the thread's id sets this one.
    const id_t tid = id_t(syscall(SYS_gettid));
    const int now = getpriority(PRIO_PROCESS, tid);
    setpriority(PRIO_PROCESS, tid, now + 10);  // lowering needs no permission; failure is harmless
#endif
}

void name_this_thread(const char* name) {
#if defined(__linux__)
    pthread_setname_np(pthread_self(), name);  // a name too long fails, harmlessly
#else
    (void)name;
#endif
}

}  // namespace fsot::studio
