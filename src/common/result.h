// Expected failures as values (STYLE.md, practice 9): a Result<T> holds either a value or an
// Error that says what went wrong and where (file:line, message and segment, config key...).
// Errors travel to the edge (app/) and are reported there once.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace manifold {

struct Error {
  std::string what;   // what went wrong, for a person
  std::string where;  // where: "file.yaml: key start_poses[2].x", "SEN RangeScanner: segment Range"

  // "where: what", or just "what" when where is empty.
  std::string Message() const;
  // The same error with an outer context prepended to where ("outer: inner").
  Error In(const std::string& outer) const;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}       // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}   // NOLINT: implicit by design

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { assert(ok()); return std::get<0>(v_); }
  const T& value() const& { assert(ok()); return std::get<0>(v_); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { assert(!ok()); return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation that yields nothing but may fail.
struct Ok {};
using Status = Result<Ok>;
inline Status OkStatus() { return Ok{}; }

}  // namespace manifold
