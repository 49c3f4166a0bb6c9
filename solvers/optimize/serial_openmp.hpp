#pragma once

namespace fa {

//! Runs the OpenMP parallel regions that libraries open on this thread, for as long as it
//! lives, as regions of one thread.
//!
//! CHOLMOD's supernodal factorization (SuiteSparse 5) opens a region of a compile-time 4 threads
//! for each large supernode. Beside the charts' own threads on a machine of few cores they mostly
//! wait on each other (on kitten_106k a fifth of the process's CPU time went to futex calls and
//! spinning), so the scope sets the calling thread's max-active-levels ICV to 0, which leaves
//! OpenMP elsewhere in the process alone. libgomp still sets up a team for such a region and ends
//! it with a futex call, ~24k of them per factorization of a 35k-unknown chart; so, where
//! libgomp's ABI is the one in use, the region's body is also called directly on this thread
//! (serial_openmp.cpp), which is what an inactive region computes.
class SerialOpenMpScope {
 public:
  SerialOpenMpScope();
  ~SerialOpenMpScope();
  SerialOpenMpScope(const SerialOpenMpScope&) = delete;
  SerialOpenMpScope& operator=(const SerialOpenMpScope&) = delete;

  //! Whether a scope is open on the calling thread.
  static bool active();

 private:
  int previous_levels_;
  bool previously_active_;
};

}  // namespace fa
