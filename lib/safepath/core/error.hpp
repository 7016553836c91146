#pragma once
// One error type for everything a user can get wrong: a file, a field in it,
// and what was expected. Drivers print what() as a single line and exit non-zero.
#include <stdexcept>
#include <string>

namespace safepath::core {

class InputError : public std::runtime_error {
 public:
  // where: a file path or a flag ("--alphas"); field: the entry inside it
  // ("ncols", "row 12 column 3"); expected: what would have been valid.
  InputError(const std::string& where, const std::string& field, const std::string& expected)
      : std::runtime_error(where + ": " + field + ": " + expected) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace safepath::core
