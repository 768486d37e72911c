#pragma once
#include <stdexcept>
#include <string>

namespace qs {

// Bad user input (scene values, files). The message is one line naming the key; exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that went numerically wrong (NaN, density out of range); names the step and the cell.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace qs
