#pragma once

namespace fsot::studio {

// Lowers the calling thread's scheduling priority (nice +10 on Linux; threads it starts
// inherit it). The workers (optimizer, spectra, loss) call it, so that the UI thread and the
// OpenGL driver's threads go first: where there are few cores and drawing is done on them
// (llvmpipe), the window stays responsive and the workers use what is left.
void lower_thread_priority();

}  // namespace fsot::studio
