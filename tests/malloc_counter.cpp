#include "tests/malloc_counter.hpp"

#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's hook API (declared by hand: GCC does not install its header).
extern "C" int __sanitizer_install_malloc_and_free_hooks(  // NOLINT(bugprone-reserved-identifier)
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));
#endif

namespace {
thread_local bool counting = false;
thread_local std::size_t allocations = 0;
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer owns malloc; its allocator reports every allocation to this hook instead.
namespace {
void on_malloc(const volatile void* /*pointer*/, std::size_t /*size*/) {
  if (counting) ++allocations;
}
void on_free(const volatile void* /*pointer*/) {}
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t size);  // NOLINT(bugprone-reserved-identifier): glibc's own

// NOLINTNEXTLINE(bugprone-reserved-identifier,cert-dcl58-cpp): interposes the C library's malloc
extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
#endif

namespace otec::test {

CountMallocs::CountMallocs() {
#if defined(__SANITIZE_ADDRESS__)
  static const bool installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free) != 0;
  (void)installed;
#endif
  allocations = 0;
  counting = true;
}
CountMallocs::~CountMallocs() { counting = false; }
std::size_t CountMallocs::count() const { return allocations; }

}  // namespace otec::test
