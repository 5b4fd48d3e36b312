#pragma once
#include <cstddef>

namespace fsot {

// C (rows x cols) += A^T B, with A (depth x rows) and B (depth x cols), all row-major and
// contiguous. The power spectrum's only heavy step: OpenBLAS dgemm when the build found it,
// otherwise blocked_product_accumulate.
void product_accumulate(const double* a, const double* b, double* c, std::size_t depth,
                        std::size_t rows, std::size_t cols);

// The same product as plain C++ loops, blocked so that a strip of C and the matching rows of A
// and B stay in cache. Always built, so tests can compare it with the BLAS path.
void blocked_product_accumulate(const double* a, const double* b, double* c, std::size_t depth,
                                std::size_t rows, std::size_t cols);

// True when product_accumulate calls BLAS.
bool product_uses_blas();

// The threads one product may use (OpenBLAS; the plain product always uses one). OpenBLAS
// starts its pool when it loads, from the main thread, so the pool runs at the main thread's
// priority and spins between products: a program that takes spectra on a low-priority
// worker beside a UI (the studio) asks for 1, and the product runs on the worker itself.
void set_product_threads(int threads);

}  // namespace fsot
