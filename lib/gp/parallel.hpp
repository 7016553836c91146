#pragma once
// A tiny fork-join helper for the GP's embarrassingly parallel loops (pairwise
// kernel sums, prediction blocks). Work is cut into a fixed number of blocks
// whose results the caller combines in block order, so the output does not
// depend on how many threads ran them (bit-identical across thread counts).
#include <cstddef>
#include <functional>

namespace safepath::gp {

// Threads used by the GP (default: the machine's hardware concurrency, at
// least 1). set_threads(0) restores the default.
void set_threads(int threads);
int threads();

// Calls body(b) for every b in [0, blocks), spread over threads(); the calls
// for different b must be independent. Exceptions are rethrown (first block's).
void parallel_blocks(std::size_t blocks, const std::function<void(std::size_t)>& body);

}  // namespace safepath::gp
