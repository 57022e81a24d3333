#pragma once

#include <stdexcept>

namespace uav {

/// The one exception type of the UAV library.
///
/// Thrown while validating specs (obstacles, sensors, scenarios), never while
/// stepping a simulation. The message names the place (a JSON-pointer-like
/// path such as `/obstacles/2/shape/vertices`) and the bad value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace uav
