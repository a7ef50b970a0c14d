#pragma once
// Errors a user can act on. Each names the deck path of the parameter it is about.
#include <stdexcept>
#include <string>

namespace kerf {

// A deck that is wrong: unknown name, wrong type, missing or out-of-range value. Exit code 2.
class DeckError : public std::runtime_error {
 public:
  DeckError(const std::string& path, const std::string& message)
      : std::runtime_error(path.empty() ? message : path + ": " + message), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A deck that asks for something Kerf does not do (yet). Exit code 2, never silently ignored.
class NotSupported : public DeckError {
 public:
  NotSupported(const std::string& path, const std::string& value, const std::string& why = "")
      : DeckError("", "not supported: " + path + " = " + value + (why.empty() ? "" : " (" + why + ")")) {}
};

// A run that went wrong after it started (instability, I/O failure). Exit code 3.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kerf
