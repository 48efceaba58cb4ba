// Signals as events; see signal_watcher.hpp.
#include "service/signal_watcher.hpp"

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace graspd::service {

SignalWatcher::SignalWatcher() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) throw std::system_error(errno, std::generic_category(), "pthread_sigmask");
  fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "signalfd");
}

SignalWatcher::~SignalWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

SignalEvent SignalWatcher::poll() {
  signalfd_siginfo info{};
  if (::read(fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) return SignalEvent::None;
  switch (info.ssi_signo) {
    case SIGTERM: return SignalEvent::Terminate;
    case SIGINT: return SignalEvent::Interrupt;
    case SIGHUP: return SignalEvent::Hangup;
    default: return SignalEvent::None;
  }
}

}  // namespace graspd::service
