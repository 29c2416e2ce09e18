// The one error convention of the project across module boundaries: a
// function that can fail on external input returns a Status (no value) or a
// Result<T> (a value or a Status). A Status is either OK or carries a
// message a user can act on ("field 'mass_kg' must be finite and > 0, got
// -1"), optionally prefixed with context by the caller (WithContext).
// Programming errors are asserts, not Statuses (STYLE.md "Errors").
//
// Plain value types; thread safe to read, like any value.
#ifndef RW_CORE_STATUS_H_
#define RW_CORE_STATUS_H_

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace rw::core {

// Success, or a failure with a message.
class [[nodiscard]] Status {
 public:
  // Returns the OK status.
  static Status Ok() { return Status(); }
  // Returns a failure with message. REQUIRES: message is not empty.
  static Status Error(std::string message) {
    assert(!message.empty());
    Status s;
    s.message_ = std::move(message);
    s.failed_ = true;
    return s;
  }

  // Returns true on success.
  bool ok() const { return !failed_; }
  // Returns the failure message ("" when ok()).
  const std::string& message() const { return message_; }
  // Returns this failure with "context: " in front of its message (ok stays ok).
  Status WithContext(const std::string& context) const {
    if (ok()) return *this;
    return Error(context + ": " + message_);
  }

 private:
  Status() = default;
  std::string message_;
  bool failed_ = false;
};

// A value of type T, or the Status of why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  // Holds a value (implicit, so `return value;` works).
  Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  // Holds a failure (implicit, so `return Status::Error(...)` works).
  // REQUIRES: !status.ok().
  Result(Status status) : v_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    assert(!std::get<Status>(v_).ok());
  }

  // Returns true if a value is held.
  bool ok() const { return std::holds_alternative<T>(v_); }
  // Returns the status: OK when a value is held.
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(v_); }
  // Returns the failure message ("" when ok()).
  const std::string& message() const {
    static const std::string kEmpty;
    return ok() ? kEmpty : std::get<Status>(v_).message();
  }
  // Returns the value. REQUIRES: ok().
  T& value() & {
    assert(ok());
    return std::get<T>(v_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<T>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace rw::core

#endif  // RW_CORE_STATUS_H_
