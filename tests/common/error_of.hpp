// The message of the exception a piece of code throws, for the tests that check whole
// messages: fuzzynav_test::error_of<fuzzy::Error>([&] { ... }).
#pragma once

#include <string>

#include <gtest/gtest.h>

namespace fuzzynav_test {

/// The what() of the `Error` that `f` throws; a test failure and "" when it throws none.
template <typename Error, typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type thrown";
  return {};
}

}  // namespace fuzzynav_test
