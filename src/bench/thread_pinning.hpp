// Binding the threads of the force loops to CPUs, for benchmarks that compare thread
// counts. On a shared virtual machine one CPU can run 10-30 % slower than another, and a
// one-thread case that the kernel places on either one makes "two threads over one" read
// anything from well below to above 2. Bound, thread 0
// of every case (the calling thread: the one-thread case's only one) runs on the same CPU,
// and thread t of a larger team on the t-th CPU the process may use.
//
// OpenMP keeps a pool of threads from one parallel region to the next, and a team of T
// threads is the calling thread and the pool's first T - 1 in order (libgomp, without
// OMP_PROC_BIND), so a binding made once in a team of T holds for every later team of up to
// T threads. tests/unit/thread_pinning_test.cpp checks that it does.
#pragma once

#include <vector>

namespace crater {

/// The CPUs the calling thread may run on, in increasing order (Linux); empty where the
/// system does not say.
std::vector<int> allowedCpus();

/// Restricts thread t of a team of `threads` (OpenMP's thread number; the calling thread is
/// 0) to the CPUs of sets[t % sets.size()]. Returns false if `sets` is empty, a set is empty,
/// or the system refused a binding (a thread then keeps where it may run).
bool bindTeam(int threads, const std::vector<std::vector<int>>& sets);

/// Binds thread t of teams of up to `threads` threads to the t-th allowed CPU (modulo their
/// number) and returns the CPU of each thread; empty, and nothing bound, where the system
/// has no affinity to set.
std::vector<int> pinTeamToCpus(int threads);

/// The CPUs each thread of a team of `threads` may run on now, thread by thread.
std::vector<std::vector<int>> teamCpus(int threads);

}  // namespace crater
