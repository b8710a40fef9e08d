#pragma once
// 64-bit hashing (XXH3) for state hashes in replays and for file/volume identity checks.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>

namespace rubble {

// XXH3-64 of a byte range.
std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed = 0);

// Incremental hash of a sequence of values: feed state in a fixed order, read digest().
class StateHasher {
 public:
  explicit StateHasher(std::uint64_t seed = 0);
  ~StateHasher();
  StateHasher(const StateHasher&) = delete;
  StateHasher& operator=(const StateHasher&) = delete;

  void add_bytes(const void* data, std::size_t size);

  template <class T>
  void add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "StateHasher::add needs plain data");
    add_bytes(&value, sizeof(T));
  }
  template <class T>
  void add_span(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>, "StateHasher::add_span needs plain data");
    add_bytes(values.data(), values.size_bytes());
  }

  std::uint64_t digest() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rubble
