#pragma once
// Child processes that never outlive their parent. bench-solvers runs each solve in a forked
// child (a crashing or hanging backend cannot take the benchmark down); interrupting the
// benchmark used to leave the child spinning. fork_child() fixes both ways a parent goes away:
// - the child asks the kernel for SIGKILL when its parent dies (prctl PR_SET_PDEATHSIG), which
//   covers SIGKILL of the parent and crashes; it exits at once if the parent is already gone;
// - the parent tracks its live children, and SIGINT, SIGTERM and SIGHUP (when their handler is
//   still the default) kill them before the parent dies of the same signal.
// Use it for any fork in shelfplan:
//   const pid_t pid = fork_child();
//   if (pid == 0) { ...; _exit(0); }
//   ... waitpid(pid, ...); forget_child(pid);
#include <sys/types.h>

namespace shelfplan {

// Like fork(): 0 in the child, the child's pid in the parent, -1 on failure (errno set).
pid_t fork_child();
// Stops tracking `pid` (call after waitpid has reaped it).
void forget_child(pid_t pid);
// Sends SIGKILL to every tracked child (what the signal handler does).
void kill_children();

}  // namespace shelfplan
