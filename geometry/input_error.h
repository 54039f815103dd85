#pragma once
// The one error type for bad user input (problem files, QPS files, data files, CLI values).
// Readers throw it; the command line catches it, prints what() and exits with code 2.
#include <stdexcept>
#include <string>

namespace shelfplan {

class InputError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means "not known" and is left out of the message.
  InputError(std::string file, int line, int column, std::string field, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string field_;
  std::string message_;
};

}  // namespace shelfplan
