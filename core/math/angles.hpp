// The one pair of degree constants: multiply degrees by kDegToRad for radians, radians by
// kRadToDeg for degrees.
#pragma once

namespace vizir {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace vizir
