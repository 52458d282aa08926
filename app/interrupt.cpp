#include "app/interrupt.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>

namespace otec::app {

InterruptWatcher::InterruptWatcher() {
  sigemptyset(&signals_);
  sigaddset(&signals_, SIGINT);
  sigaddset(&signals_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals_, &previous_mask_);
  thread_ = std::thread([this] { watch(); });
}

InterruptWatcher::~InterruptWatcher() {
  done_ = true;
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

void InterruptWatcher::watch() {
  // Poll with a timeout so the destructor can end the thread without sending a signal.
  const timespec tick{0, 100'000'000};
  while (!done_) {
    const int received = sigtimedwait(&signals_, nullptr, &tick);
    if (received <= 0) continue;
    if (stop_) {
      static const char message[] = "otec-crl: second interrupt: exiting without writing results\n";
      (void)!::write(STDERR_FILENO, message, sizeof message - 1);
      std::_Exit(130);
    }
    signal_ = received;
    stop_ = true;
  }
}

}  // namespace otec::app
