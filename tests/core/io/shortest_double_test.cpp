// writeShortest() must write exactly what std::to_chars (the formatting every CSV had before it)
// writes, byte for byte, on every kind of double: its fast range (normal, 2^-70 .. 2^53) and
// the values it hands to std::to_chars.
#include "core/io/shortest_double.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/io/csv_writer.hpp"

namespace vizir {
namespace {

std::string reference(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

/// writeShortest's text; fails when it writes beyond its declared room.
std::string shortest(double x) {
  char buf[64];
  std::memset(buf, '#', sizeof buf);
  const char* end = writeShortest(buf, x);
  for (int i = kShortestDoubleRoom; i < static_cast<int>(sizeof buf); ++i)
    EXPECT_EQ(buf[i], '#') << "wrote past its room for " << reference(x);
  EXPECT_LE(end - buf, kShortestDoubleChars);
  return std::string(static_cast<const char*>(buf), end);
}

double fromBits(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

/// Counts the values whose text differs (and reports the first few).
struct Comparison {
  int checked = 0, differing = 0;
  void operator()(double x) {
    ++checked;
    const std::string a = reference(x), b = shortest(x);
    if (a != b && ++differing <= 10) ADD_FAILURE() << "to_chars '" << a << "', writeShortest '" << b << "'";
  }
};

TEST(ShortestDouble, EdgeValuesAsToChars) {
  Comparison same;
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.1, 0.2, 0.3, 0.5, 1.5, 2.5, 1e-3, 1e-4, 1e-5, 1.5e-5,
                   123456.0, 1234567.0, 12345678.9, 86400.0, 864000.0, 100000.0, 1000000.0,
                   1e15, 1e16, 1e17, 1e21, 1e22, 1e23, 9007199254740991.0, 9007199254740992.0,
                   9007199254740993.0, 4503599627370495.5, 0.30000000000000004,
                   6.02214076e23, 6.62607015e-34, 1.7976931348623157e308, 2.2250738585072014e-308,
                   5e-324, std::ldexp(1.0, -70), std::ldexp(1.0, -71), std::nextafter(std::ldexp(1.0, -70), 0.0),
                   std::ldexp(1.0, 53), std::nextafter(std::ldexp(1.0, 53), 0.0), 6786000.123456789,
                   -7543.2109876543211, 7.2921150e-5, inf, -inf, std::nan(""), -std::nan("")})
    same(x);
  EXPECT_EQ(same.differing, 0);
  EXPECT_EQ(shortest(-0.0), "-0");
  EXPECT_EQ(shortest(86400.0), "86400");
  EXPECT_EQ(shortest(1e-5), "1e-05");
  EXPECT_EQ(shortest(0.001), "0.001");  // as long as 1e-03: fixed
  EXPECT_EQ(shortest(0.0001), "1e-04");
  EXPECT_EQ(shortest(6786000.123456789), "6786000.123456789");
}

TEST(ShortestDouble, RandomValuesOfEveryKindAsToChars) {
  std::mt19937_64 rng(20261218);
  Comparison same;
  std::uniform_int_distribution<int> fast_exponent(953 - 2, 1075 + 2);  // a margin either side
  for (int i = 0; i < 60000; ++i) {
    const std::uint64_t u = rng();
    same(fromBits(u));  // any bit pattern: every exponent, subnormals, NaN and infinities
    // the fast range: a random significand at each binary exponent around 2^-70 .. 2^53
    const double fast = fromBits((u & 0x800fffffffffffffULL) | (std::uint64_t(fast_exponent(rng)) << 52));
    same(fast);
    same(std::nextafter(fast, 0.0));
    // short decimals (the fixed/scientific choice and its bounds), their neighbours
    const double d = double(rng() % 1000000) * std::pow(10.0, int(rng() % 46) - 30);
    same(d);
    same(-d);
    same(std::nextafter(d, 0.0));
    same(std::nextafter(d, 1e300));
    // few significant bits: powers of two (the narrower interval below them), exact halves and
    // quarters where two candidates can be equally close (ties to even digits)
    same(std::ldexp(double(rng() % (1u << 20)), int(rng() % 160) - 100));
    same(std::ldexp(double(2 * (rng() % 100000) + 1), -int(rng() % 4) - 1));
    // whole numbers of every size
    same(double(rng() >> (rng() % 64)));
  }
  EXPECT_EQ(same.checked, 60000 * 10);
  EXPECT_EQ(same.differing, 0);
}

TEST(ShortestDouble, CsvFieldsAreToCharsTextAndNonFiniteValuesEmpty) {
  CsvRow row;
  row.add(6786000.123456789).add(-0.0).add(std::nan("")).add(1e-5).add(std::numeric_limits<double>::infinity()).add(3);
  EXPECT_EQ(row.text(), reference(6786000.123456789) + ",-0,," + reference(1e-5) + ",,3");
}

}  // namespace
}  // namespace vizir
