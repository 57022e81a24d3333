#pragma once

#include <stdexcept>
#include <string>

namespace fuzzy {

/// The one exception type of the fuzzy library.
///
/// Thrown while loading, validating or compiling a rulebase, never while
/// evaluating one. The message names the place (a JSON pointer such as
/// `/inputs/0/terms/2/params`, or `line:column` inside a rule) and the value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fuzzy
