#include "app/io/stop_signals.h"

#include <string.h>

#include <csignal>
#include <string>

namespace teleopsim::app {
namespace {

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kCount = sizeof kStopSignals / sizeof kStopSignals[0];

volatile std::sig_atomic_t g_received = 0;
int g_depth = 0;  // live StopSignals; the outermost installs and restores
struct sigaction g_previous[kCount];
bool g_installed[kCount] = {};

extern "C" void OnStopSignal(int signal_number) {
  if (g_received == 0)
    g_received = signal_number;
}

}  // namespace

Interrupted::Interrupted(double t_s, int signal_number)
    : std::runtime_error("interrupted by " + StopSignals::Name(signal_number)),
      t_s_(t_s),
      signal_number_(signal_number) {}

StopSignals::StopSignals(bool restart_calls) {
  if (g_depth++ > 0)
    return;
  g_received = 0;
  for (int i = 0; i < kCount; ++i) {
    sigaction(kStopSignals[i], nullptr, &g_previous[i]);
    g_installed[i] = g_previous[i].sa_handler != SIG_IGN;
    if (!g_installed[i])
      continue;
    struct sigaction action = {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | (restart_calls ? SA_RESTART : 0);
    sigaction(kStopSignals[i], &action, nullptr);
  }
}

StopSignals::~StopSignals() {
  if (--g_depth > 0)
    return;
  for (int i = 0; i < kCount; ++i) {
    if (g_installed[i])
      sigaction(kStopSignals[i], &g_previous[i], nullptr);
    g_installed[i] = false;
  }
}

std::string StopSignals::Name(int signal_number) {
  return std::string("SIG") + sigabbrev_np(signal_number);
}

int StopSignals::Received() {
  return g_received;
}

}  // namespace teleopsim::app
