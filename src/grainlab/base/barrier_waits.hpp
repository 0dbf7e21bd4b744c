#pragma once
// How OpenMP threads wait at a barrier: a short spin, then sleep (GOMP_SPINCOUNT=300).
//
// libgomp's default lets a thread that reaches a barrier first spin for up to 300,000 pauses
// (milliseconds) before it sleeps. Beside another busy process that spinning thread takes the
// core its descheduled partner needs, and a 2-thread run falls to half the speed of one thread.
// A spin of 300 pauses (some microseconds) still catches a partner that is running, and leaves
// the core when it is not (docs/performance.md, "Shared cores"). libgomp reads its settings once,
// when the program is loaded, so they cannot be changed from main(): the program sets them and
// starts itself again. A wait policy or spin count that the user set is kept.

#include <string>

namespace grainlab {

/// Sets the short spin for the processes this one starts (unless the user set OMP_WAIT_POLICY
/// or GOMP_SPINCOUNT); this process's own threads keep the waits they began with.
void prefer_short_barrier_spins();

/// For a process about to run `threads` OpenMP threads: when more than one and neither the short
/// spin nor a user's choice is set, sets it and executes this program again with the same
/// arguments. Returns when nothing was to be done, or when the program could not be started again
/// (then libgomp's default waits stay). Call it before anything is printed or opened.
void restart_with_short_barrier_spins(char** argv, int threads);

/// The waits this process's threads use: "GOMP_SPINCOUNT=300", the user's setting in the same
/// form, or "default".
std::string barrier_waits();

} // namespace grainlab
