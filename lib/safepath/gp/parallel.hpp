#pragma once
// The GP's share of the cores and its embarrassingly parallel loops (pairwise
// kernel sums, prediction blocks), on core/parallel.hpp's pool. Work is cut
// into a fixed number of blocks whose results the caller combines in block
// order, so the output does not depend on how many threads ran them
// (bit-identical across thread counts).
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

namespace safepath::gp {

// Threads used by the GP (default: the machine's hardware concurrency, at
// least 1). set_threads(0) restores the default.
void set_threads(int threads);
int threads();
// A study's split of the cores between `jobs` units running at once:
// set_threads(gp_threads) if gp_threads > 0, else the hardware threads
// divided among the jobs (at least 1 each).
void share_cores(int jobs, int gp_threads);

// Calls body(b) for every b in [0, blocks), spread over threads(); the calls
// for different b must be independent. Errors: core/parallel.hpp's rule (no
// block starts after one threw; the lowest-numbered block's is rethrown).
void parallel_blocks(std::size_t blocks, const std::function<void(std::size_t)>& body);

// Column ranges [b_k, b_k+1) of an n x n lower triangle (rows j >= i in column
// i) with about equal pair counts: min(n / 16, max_blocks) of them, at least
// one. Fixed by n and max_blocks alone, so sums combined in block order are
// the same whatever number of threads runs the blocks.
std::vector<Eigen::Index> triangle_blocks(Eigen::Index n, Eigen::Index max_blocks);
// Copies the strict lower triangle of a square matrix into its upper one, in
// the column ranges of triangle_blocks, so the matrix is exactly symmetric.
void mirror_lower_triangle(Eigen::Ref<Eigen::MatrixXd> m, const std::vector<Eigen::Index>& bounds);

}  // namespace safepath::gp
