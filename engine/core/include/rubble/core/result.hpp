#pragma once
// Result<T>: the value of an operation that can legitimately fail (files, shaders, user input),
// or an Error whose message a user understands ("brain.raw: file is truncated ...").

#include <sstream>
#include <string>
#include <utility>
#include <variant>

#include "rubble/core/assert.hpp"

namespace rubble {

// A failure that is reported to a person, not a programmer.
struct Error {
  std::string message;
};

// Joins any streamable values into one string: str("read ", n, " bytes").
template <class... Args>
std::string str(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}

// Builds an Error from streamable pieces.
template <class... Args>
Error make_error(const Args&... args) {
  return Error{str(args...)};
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}        // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}    // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & {
    RUBBLE_ASSERT(ok(), "Result::value() called on an error");
    return std::get<T>(state_);
  }
  const T& value() const& {
    RUBBLE_ASSERT(ok(), "Result::value() called on an error");
    return std::get<T>(state_);
  }
  T&& value() && {
    RUBBLE_ASSERT(ok(), "Result::value() called on an error");
    return std::get<T>(std::move(state_));
  }
  const Error& error() const {
    RUBBLE_ASSERT(!ok(), "Result::error() called on a value");
    return std::get<Error>(state_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT: implicit by design

  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    RUBBLE_ASSERT(failed_, "Result::error() called on a success");
    return error_;
  }

 private:
  Error error_;
  bool failed_ = false;
};

// Success for Result<void>.
inline Result<void> success() { return {}; }

}  // namespace rubble

// Evaluates a Result-returning expression; on error returns its Error from the caller.
#define RUBBLE_TRY(decl, expr)                          \
  auto RUBBLE_TRY_CONCAT(rubble_try_, __LINE__) = (expr); \
  if (!RUBBLE_TRY_CONCAT(rubble_try_, __LINE__).ok())    \
    return RUBBLE_TRY_CONCAT(rubble_try_, __LINE__).error(); \
  decl = std::move(RUBBLE_TRY_CONCAT(rubble_try_, __LINE__)).value()
// The same for a Result<void>: on error returns its Error from the caller.
#define RUBBLE_TRY_VOID(expr)                                  \
  if (auto RUBBLE_TRY_CONCAT(rubble_try_, __LINE__) = (expr); \
      !RUBBLE_TRY_CONCAT(rubble_try_, __LINE__).ok())          \
  return RUBBLE_TRY_CONCAT(rubble_try_, __LINE__).error()
#define RUBBLE_TRY_CONCAT_INNER(a, b) a##b
#define RUBBLE_TRY_CONCAT(a, b) RUBBLE_TRY_CONCAT_INNER(a, b)
