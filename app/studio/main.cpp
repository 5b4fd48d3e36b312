#include <cstdio>
#include <exception>

#include "app/studio/studio_app.h"
#include "core/analysis/matrix_product.h"
#include "core/error.h"

int main(int argc, char** argv) {
    fsot::studio::StudioOptions options;
    if (int status = fsot::studio::parse_studio_options(argc, argv, &options); status >= 0)
        return status;
    // Spectra are taken on the spectrum worker's own thread, below the UI's priority; a BLAS
    // pool would run at the UI's and take its cores (core/analysis/matrix_product.h).
    fsot::set_product_threads(1);
    // Errors inside the app show in its status bar and log; only failing to open a window
    // at all ends up here.
    try {
        fsot::studio::StudioApp app(options);
        return app.run();
    } catch (const fsot::Error& e) {
        std::fprintf(stderr, "fsot-studio: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fsot-studio: internal error: %s\n", e.what());
        return 2;
    }
}
