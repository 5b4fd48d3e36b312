#pragma once

namespace fsot::test {

// `fsot_gl_interop_tests --bench`: the studio's two ways of getting CUDA points into a GL
// vertex buffer, timed on this machine's GPU (a Markdown table on stdout). Non-zero when the
// GL context is not on a CUDA device.
int interop_bench();

}  // namespace fsot::test
