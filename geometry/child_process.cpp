#include "geometry/child_process.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <mutex>

namespace shelfplan {
namespace {

// A fixed table the signal handler can read without locks or allocation.
constexpr int kMaxChildren = 256;
std::atomic<pid_t> g_children[kMaxChildren];

void on_fatal_signal(int sig) {
  kill_children();
  ::signal(sig, SIG_DFL);  // die of the same signal, so the exit status tells the truth
  ::raise(sig);
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = on_fatal_signal;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

void track(pid_t pid) {
  for (auto& slot : g_children) {
    pid_t empty = 0;
    if (slot.compare_exchange_strong(empty, pid)) return;
  }
  // More than kMaxChildren at once: this one still dies with the parent via PDEATHSIG.
}

}  // namespace

pid_t fork_child() {
  install_handlers_once();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child inherits the handlers; it has no children of its own to kill.
    for (auto& slot : g_children) slot.store(0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
    return 0;
  }
  if (pid > 0) track(pid);
  return pid;
}

void forget_child(pid_t pid) {
  for (auto& slot : g_children) {
    pid_t p = pid;
    if (slot.compare_exchange_strong(p, 0)) return;
  }
}

void kill_children() {
  for (auto& slot : g_children) {
    const pid_t p = slot.load();
    if (p > 0) ::kill(p, SIGKILL);
  }
}

}  // namespace shelfplan
