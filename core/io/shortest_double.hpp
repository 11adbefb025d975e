// The shortest text that reads back to the same double, byte for byte what std::to_chars(first,
// last, x) writes (libstdc++: Ryu's shortest digits, then fixed or scientific by its length
// rule), faster for the values output files are made of. Schubfach (R. Giulietti, "The Schubfach
// way to render doubles", 2020, fig. 7) finds the digits with exact integer arithmetic for normal
// doubles of magnitude 2^-70 .. 2^53, where the power of ten it needs is exact in 128 bits; every
// other value (zero, subnormals, large numbers, NaN, infinities) goes to std::to_chars itself.
#pragma once

namespace vizir {

/// Longest text writeShortest() produces ("-2.2250738585072014e-308").
constexpr int kShortestDoubleChars = 24;
/// The room writeShortest() needs at p: it may write past the text's end, up to this many chars.
constexpr int kShortestDoubleRoom = 40;

/// Writes x at p (room for kShortestDoubleRoom chars) and returns the text's end; no terminator.
char* writeShortest(char* p, double x);

}  // namespace vizir
