#pragma once
// safepath: internal (a compiler attribute for the library's hot loops; not installed)
// SAFEPATH_VECTOR_CLONES marks a hot loop to be compiled twice, for baseline
// x86-64 (SSE2, 2 doubles a vector) and for AVX2 (4), the loader choosing the
// one the CPU runs (GCC's and Clang's target_clones). AVX2 without FMA: the
// same IEEE operations in the same order, so both clones give the same bits
// and results do not depend on the machine. Elsewhere it expands to nothing.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define SAFEPATH_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SAFEPATH_VECTOR_CLONES
#endif
