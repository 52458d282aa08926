#pragma once
// The random streams of a learner's seed, one per use.
#include <cstdint>

namespace otec {

// Independent random streams of one seed, so that adding a use never shifts another.
// A replay method's memory minibatches of task k draw from stream kMemoryStream + k; a method's
// task sample of consolidation segment s from kSampleStream + s.
enum RngStream : std::uint64_t {
  kInitStream = 0,
  kActionStream = 1,
  kMinibatchStream = 2,
  kFisherStream = 3,
  kMixingStream = 4,       // the gradual protocol's draws of which regime serves a step
  kPolicyNoiseStream = 5,  // SAC: the reparameterized samples ε of its gradient steps
  kMemoryStream = 1000,
  kSampleStream = 2000
};

}  // namespace otec
