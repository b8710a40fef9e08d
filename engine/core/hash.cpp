#include "rubble/core/hash.hpp"

#include <xxhash.h>

#include "rubble/core/assert.hpp"

namespace rubble {

std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed) {
  return XXH3_64bits_withSeed(data, size, seed);
}

struct StateHasher::State {
  XXH3_state_t* xxh = nullptr;
};

StateHasher::StateHasher(std::uint64_t seed) : state_(std::make_unique<State>()) {
  state_->xxh = XXH3_createState();
  RUBBLE_ASSERT(state_->xxh != nullptr, "XXH3_createState failed (out of memory)");
  XXH3_64bits_reset_withSeed(state_->xxh, seed);
}

StateHasher::~StateHasher() { XXH3_freeState(state_->xxh); }

void StateHasher::add_bytes(const void* data, std::size_t size) {
  XXH3_64bits_update(state_->xxh, data, size);
}

std::uint64_t StateHasher::digest() const { return XXH3_64bits_digest(state_->xxh); }

}  // namespace rubble
