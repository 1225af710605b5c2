#pragma once
// A value or a typed error: the core's failure channel (C++20 has no std::expected).
#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace lost::core {

// An error code of enum type E with a human-readable message.
template <class E>
struct Error {
  E code;
  std::string message;
};

template <class T, class E>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}                 // NOLINT: implicit by design
  Expected(Error<E> error) : v_(std::move(error)) {}          // NOLINT: implicit by design

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  const T& value() const& { assert(has_value()); return std::get<0>(v_); }
  T& value() & { assert(has_value()); return std::get<0>(v_); }
  T&& value() && { assert(has_value()); return std::get<0>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  const Error<E>& error() const { assert(!has_value()); return std::get<1>(v_); }

 private:
  std::variant<T, Error<E>> v_;
};

}  // namespace lost::core
