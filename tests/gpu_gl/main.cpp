// The interop tests' runner; `--bench` times the two upload paths instead.
#include <string>

#ifndef FSOT_CATCH3
#define CATCH_CONFIG_RUNNER
#endif
#include "tests/catch.h"
#include "tests/gpu_gl/interop_bench.h"

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "--bench") return fsot::test::interop_bench();
    return Catch::Session().run(argc, argv);
}
