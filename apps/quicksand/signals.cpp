#include "signals.hpp"

#include <csignal>
#include <cstdlib>
#include <string>

#include <sys/types.h>

namespace quicksand::cli {

namespace {
volatile std::sig_atomic_t received = 0;
// The study driver that started this run (QUICKSAND_STUDY_DRIVER), or 0: its repeated signals
// do not count as a second one (see install_signal_handlers).
pid_t study_driver = 0;

bool repeated_by_driver(const siginfo_t* info) {
  return study_driver != 0 && info != nullptr && info->si_code == SI_USER && info->si_pid == study_driver;
}

// The first signal asks for a clean end; a second one takes the default action at once.
extern "C" void on_stop_signal(int signal, siginfo_t* info, void*) {
  if (received != 0) {
    if (repeated_by_driver(info)) return;
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  received = signal;
}

pid_t driver_from_environment() {
  const char* text = std::getenv("QUICKSAND_STUDY_DRIVER");
  if (text == nullptr) return 0;
  char* end = nullptr;
  const long pid = std::strtol(text, &end, 10);
  return (end != text && *end == '\0' && pid > 1) ? static_cast<pid_t>(pid) : 0;
}
}  // namespace

void install_signal_handlers() {
  study_driver = driver_from_environment();
  struct sigaction stop {};
  stop.sa_sigaction = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  stop.sa_flags = SA_RESTART | SA_SIGINFO;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(s, nullptr, &old);
    if (old.sa_handler != SIG_IGN) sigaction(s, &stop, nullptr);  // nohup's ignored SIGHUP stays ignored
  }
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

int pending_signal() { return received; }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace quicksand::cli
