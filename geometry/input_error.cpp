#include "geometry/input_error.h"

namespace shelfplan {
namespace {
std::string format(const std::string& file, int line, int column, const std::string& field,
                   const std::string& message) {
  // Appends one piece at a time: GCC 12 warns falsely (-Wrestrict) on chained operator+.
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out.append(":").append(std::to_string(line));
    if (column > 0) out.append(":").append(std::to_string(column));
  }
  out.append(": ");
  if (!field.empty()) out.append(field).append(": ");
  out.append(message);
  return out;
}
}  // namespace

InputError::InputError(std::string file, int line, int column, std::string field,
                       std::string message)
    : std::runtime_error(format(file, line, column, field, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace shelfplan
