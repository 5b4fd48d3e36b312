#include "core/analysis/matrix_product.h"

#include <algorithm>

#ifdef FSOT_HAVE_BLAS
#include <cblas.h>
#endif

namespace fsot {

namespace {

constexpr std::size_t kTileRows = 4, kTileCols = 8;  // a 4 x 8 tile of C lives in registers
constexpr std::size_t kDepthBlock = 256;             // a 256-deep panel of B stays in cache

// C[r][k] += sum over d in [d0, d1) of A[d][r] B[d][k] for a tile of C, the bounds clipped
// to the matrix. Fixed trip counts let the compiler keep `tile` in vector registers.
void multiply_tile(const double* a, const double* b, double* c, std::size_t rows, std::size_t cols,
                   std::size_t d0, std::size_t d1, std::size_t r0, std::size_t k0) {
    double tile[kTileRows][kTileCols] = {};
    if (r0 + kTileRows <= rows && k0 + kTileCols <= cols) {
        for (std::size_t d = d0; d < d1; ++d) {
            const double* a_row = a + d * rows + r0;
            const double* b_row = b + d * cols + k0;
            for (std::size_t i = 0; i < kTileRows; ++i)
                for (std::size_t j = 0; j < kTileCols; ++j) tile[i][j] += a_row[i] * b_row[j];
        }
    } else {
        const std::size_t nr = std::min(kTileRows, rows - r0), nk = std::min(kTileCols, cols - k0);
        for (std::size_t d = d0; d < d1; ++d)
            for (std::size_t i = 0; i < nr; ++i)
                for (std::size_t j = 0; j < nk; ++j)
                    tile[i][j] += a[d * rows + r0 + i] * b[d * cols + k0 + j];
    }
    for (std::size_t i = 0; i < kTileRows && r0 + i < rows; ++i)
        for (std::size_t j = 0; j < kTileCols && k0 + j < cols; ++j)
            c[(r0 + i) * cols + k0 + j] += tile[i][j];
}

}  // namespace

void blocked_product_accumulate(const double* a, const double* b, double* c, std::size_t depth,
                                std::size_t rows, std::size_t cols) {
    for (std::size_t d0 = 0; d0 < depth; d0 += kDepthBlock) {
        const std::size_t d1 = std::min(depth, d0 + kDepthBlock);
        for (std::size_t r0 = 0; r0 < rows; r0 += kTileRows)
            for (std::size_t k0 = 0; k0 < cols; k0 += kTileCols)
                multiply_tile(a, b, c, rows, cols, d0, d1, r0, k0);
    }
}

void product_accumulate(const double* a, const double* b, double* c, std::size_t depth,
                        std::size_t rows, std::size_t cols) {
#ifdef FSOT_HAVE_BLAS
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, static_cast<int>(rows),
                static_cast<int>(cols), static_cast<int>(depth), 1.0, a, static_cast<int>(rows), b,
                static_cast<int>(cols), 1.0, c, static_cast<int>(cols));
#else
    blocked_product_accumulate(a, b, c, depth, rows, cols);
#endif
}

void set_product_threads(int threads) {
#ifdef FSOT_HAVE_BLAS
    openblas_set_num_threads(threads);
#else
    (void)threads;
#endif
}

bool product_uses_blas() {
#ifdef FSOT_HAVE_BLAS
    return true;
#else
    return false;
#endif
}

}  // namespace fsot
