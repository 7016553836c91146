#pragma once
// The library's one fork-join pool: n independent jobs on k workers (the
// calling thread is one of them). Used for a study's units (core/unit_runner)
// and, through gp/parallel.hpp, for the GP's blocks of work.
//
// Error rule: once a job has thrown, no further job starts; those already
// running finish, and then the exception of the lowest-numbered job that
// threw is rethrown. With one worker that is simply the first failure, in
// order; with several it is the same failure whenever only one job fails,
// whatever the timing. A long study thus stops soon after a crash, and the
// saved units of the jobs that did finish stay for the resume.
#include <functional>

namespace safepath::core {

// Runs job(i) for i in [0, n) on min(workers, n) threads; workers <= 1: in
// order, on this thread. The jobs must be independent.
void parallel_for(int n, int workers, const std::function<void(int)>& job);

}  // namespace safepath::core
