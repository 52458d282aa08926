#pragma once
// Counts heap allocations on the calling thread while a scope is active, by interposing
// malloc in the test binary (glibc), or through AddressSanitizer's allocator hooks. Eigen's own EIGEN_RUNTIME_NO_MALLOC
// check is an assertion, compiled out of Release builds; this counter is not.
#include <cstddef>

namespace otec::test {

class CountMallocs {
 public:
  CountMallocs();
  ~CountMallocs();
  CountMallocs(const CountMallocs&) = delete;
  CountMallocs& operator=(const CountMallocs&) = delete;
  std::size_t count() const;
};

}  // namespace otec::test
