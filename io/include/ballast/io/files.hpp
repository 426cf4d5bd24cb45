// File helpers shared by every reader and writer: input errors that name the file and line, and
// writes that go to a temporary name and are renamed into place, so a crash never leaves a half file.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace ballast::io {

// Malformed user input. what() reads "FILE:LINE: message" (or "FILE: message" when line is 0).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// A file that cannot be written (missing folder, no permission, disk full).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

// Temporary sibling name used while `path` is being written.
std::string temporaryPathFor(const std::string& path);

// Renames the finished temporary file onto `path`; throws OutputError on failure.
void commitTemporary(const std::string& temporary, const std::string& path);

// Writes `path` through `write` into a temporary sibling and renames it into place. On any exception
// the temporary is removed and `path` is left as it was.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace ballast::io
