#pragma once

namespace fsot::studio {

// Lowers the calling thread's scheduling priority (nice +10 on Linux; threads it starts
// inherit it). The workers (optimizer, spectra, loss) call it, so that the UI thread and the
// OpenGL driver's threads go first: where there are few cores and drawing is done on them
// (llvmpipe), the window stays responsive and the workers use what is left.
void lower_thread_priority();

// Names the calling thread (Linux: 15 characters at most, as top -H and /proc show it; threads
// it starts inherit the name). The benchmark charges CPU time to threads by name
// (thread_cpu.h).
void name_this_thread(const char* name);

}  // namespace fsot::studio
