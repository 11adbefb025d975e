// Error kinds that cross the core's boundary. Both mean "the user's input has no valid answer";
// the CLI turns them into exit status 2 with the message on stderr, the GUI into a dialog.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace vizir {

/// Bad input: a file, a field or an option is wrong. The message names the place.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Geometry or dynamics with no answer for valid input: the ray misses the Earth, the route is
/// out of reach, the curvature is beyond the actuators. The message says where and when.
class NoSolutionError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace vizir
