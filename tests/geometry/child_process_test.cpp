// fork_child: a child never outlives its parent, whether the parent is killed by SIGKILL
// (PR_SET_PDEATHSIG) or interrupted by SIGTERM / SIGINT (the parent's handler kills it first).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "geometry/child_process.h"

namespace shelfplan {
namespace {

// Running or sleeping; a zombie (dead, not yet reaped by whoever adopted it) counts as dead.
bool alive(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return false;
  const size_t paren = line.rfind(')');
  if (paren == std::string::npos || paren + 2 >= line.size()) return false;
  const char state = line[paren + 2];
  return state != 'Z' && state != 'X';
}

// Forks a "parent" that starts a sleeping child with fork_child and reports its pid, then kills
// the parent with `sig`; returns whether the child was gone within 2 s.
bool child_dies_with_parent(int sig) {
  int fds[2];
  if (::pipe(fds) != 0) return false;
  const pid_t parent = ::fork();
  if (parent == 0) {
    ::close(fds[0]);
    const pid_t child = fork_child();
    if (child == 0) {
      for (;;) ::pause();
    }
    if (::write(fds[1], &child, sizeof child) != sizeof child) ::_exit(3);
    for (;;) ::pause();
  }
  ::close(fds[1]);
  pid_t child = 0;
  const bool got = ::read(fds[0], &child, sizeof child) == sizeof child;
  ::close(fds[0]);
  ::kill(parent, sig);
  int status = 0;
  ::waitpid(parent, &status, 0);
  if (!got) return false;
  // The child is re-parented (to init or a subreaper) and reaped there; poll until it is gone.
  for (int i = 0; i < 200 && alive(child); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const bool gone = !alive(child);
  if (!gone) ::kill(child, SIGKILL);
  return gone && WIFSIGNALED(status) && WTERMSIG(status) == sig;
}

TEST(ChildProcess, DiesWhenTheParentIsTerminated) { EXPECT_TRUE(child_dies_with_parent(SIGTERM)); }
TEST(ChildProcess, DiesWhenTheParentIsInterrupted) { EXPECT_TRUE(child_dies_with_parent(SIGINT)); }
TEST(ChildProcess, DiesWhenTheParentIsKilled) { EXPECT_TRUE(child_dies_with_parent(SIGKILL)); }

}  // namespace
}  // namespace shelfplan
