#include "tests/malloc_counter.hpp"

#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
#define OTEC_MALLOC_COUNTER 0  // the sanitizer owns malloc
#else
#define OTEC_MALLOC_COUNTER 1
#endif

namespace {
thread_local bool counting = false;
thread_local std::size_t allocations = 0;
}  // namespace

#if OTEC_MALLOC_COUNTER
extern "C" void* __libc_malloc(std::size_t size);  // NOLINT(bugprone-reserved-identifier): glibc's own

// NOLINTNEXTLINE(bugprone-reserved-identifier,cert-dcl58-cpp): interposes the C library's malloc
extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
#endif

namespace otec::test {

CountMallocs::CountMallocs() {
  allocations = 0;
  counting = true;
}
CountMallocs::~CountMallocs() { counting = false; }
std::size_t CountMallocs::count() const { return allocations; }
bool malloc_counting_supported() { return OTEC_MALLOC_COUNTER != 0; }

}  // namespace otec::test
