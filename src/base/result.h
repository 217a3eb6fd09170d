// Errors as values. Every failure caused by user data (a file, a flag, a checkpoint) travels as an
// Error with a location and a hint; the CLI prints it as `FILE:LINE:COL: error: WHAT` + `hint:`
// and the GUI shows it in its error panel. Asserts are kept for programmer invariants only.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace mocast {

// What an error is about: the input data (a file, at a place in it) or how mocast was asked to
// do something (a flag, a dialog field), which has no file. See base/user_error.h.
enum class ErrorKind { Input, Usage };

struct Error {
  ErrorKind kind = ErrorKind::Input;
  std::string file;  // path of the input at fault ("" when there is none, e.g. a bad flag)
  int line = 0;      // 1-based; 0 when the error is about the file as a whole
  int col = 0;       // 1-based; 0 when unknown
  std::string what;  // one line, lower case, no trailing period
  std::string hint;  // what the user can do about it

  // `FILE:LINE:COL: error: WHAT` newline `hint: HINT`; a usage error's place is the command line
  // (`command-line:1:0`), the line the CLI prints.
  std::string format() const;
  // For a window: `FILE:LINE:COL: error: WHAT` for input errors, `error: WHAT` for usage errors
  // (a dialog field is not a command line), then the hint.
  std::string formatForDisplay() const;
};

Error makeError(std::string file, int line, int col, std::string what, std::string hint);

// A value or an Error. Small on purpose: ok(), value(), error(), and moving the value out.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok() && "Result::value() on an error: check ok() first");
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok() && "Result::value() on an error: check ok() first");
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok() && "Result::value() on an error: check ok() first");
    return std::get<0>(std::move(state_));
  }
  const Error& error() const {
    assert(!ok() && "Result::error() on a value: check ok() first");
    return std::get<1>(state_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() {
  return Ok{};
}

}  // namespace mocast

// Propagate an error from an expression returning Result<...>/Status.
#define MOCAST_TRY(expr)                                             \
  do {                                                               \
    auto&& mocast_try_result_ = (expr);                              \
    if (!mocast_try_result_.ok()) return mocast_try_result_.error(); \
  } while (0)

// Declares (or assigns) `lhs` from an expression returning Result<T>, or returns its error:
//   MOCAST_ASSIGN_OR_RETURN(motion::Clip clip, motion::loadClip(path));
#define MOCAST_ASSIGN_OR_RETURN(lhs, expr) \
  MOCAST_ASSIGN_OR_RETURN_IMPL_(MOCAST_RESULT_NAME_(__LINE__), lhs, expr)
#define MOCAST_RESULT_NAME_(line) MOCAST_RESULT_NAME_JOIN_(mocast_result_, line)
#define MOCAST_RESULT_NAME_JOIN_(a, b) a##b
#define MOCAST_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                  \
  if (!tmp.ok()) return tmp.error();                  \
  lhs = std::move(tmp).value()
