#include "core/io/shortest_double.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace vizir {
namespace {

using u64 = std::uint64_t;
using u128 = unsigned __int128;

// floor(log10(2^e)), floor(log10(3/4 2^e)), floor(log2(10^e)) by fixed-point products
// (Giulietti 2020, §9.6, valid far beyond the exponents used here).
int floorLog10Pow2(int e) { return static_cast<int>((std::int64_t(e) * 661971961083LL) >> 41); }
int floorLog10ThreeQuartersPow2(int e) {
  return static_cast<int>((std::int64_t(e) * 661971961083LL - 274743187321LL) >> 41);
}
constexpr int floorLog2Pow10(int e) { return static_cast<int>((std::int64_t(e) * 913124641741LL) >> 38); }

/// The powers 10^m, m = 0..37, as g = 10^m 2^(125 - floor(log2 10^m)), in [2^125, 2^126): exact
/// (Giulietti's g, §9.8, which is floor(.) + 1 where 10^m does not fit; here it always does).
constexpr int kMaxPow10 = 37;
constexpr std::array<u128, kMaxPow10 + 1> kG = [] {
  std::array<u128, kMaxPow10 + 1> g{};
  u128 p = 1;
  for (int m = 0; m <= kMaxPow10; ++m, p *= 10) g[m] = p << (125 - floorLog2Pow10(m));
  return g;
}();

/// Round to odd of g cp / 2^127 (§9.9): the floor, with its last bit set when inexact. Exact
/// here (the whole 190-bit product), so comparisons with multiples of 4 below are exact.
u64 roundToOdd(u128 g, u64 cp) {
  const u128 lo = static_cast<u128>(static_cast<u64>(g)) * cp;
  const u128 mid = static_cast<u128>(static_cast<u64>(g >> 64)) * cp + (lo >> 64);
  const u64 whole = static_cast<u64>(mid >> 63);
  const bool inexact = (static_cast<u64>(mid) & ((u64(1) << 63) - 1)) != 0 || static_cast<u64>(lo) != 0;
  return whole | static_cast<u64>(inexact);
}

struct Decimal {
  u64 digits;  ///< without trailing zeros
  int exponent;
};

/// The shortest decimal in the rounding interval of c 2^q (c in [2^52, 2^53), q <= 0), the
/// closest to it among those, ties to even digits: Schubfach's skeleton (fig. 7). False when
/// the power of ten it needs is beyond kG.
bool toDecimal(u64 c, int q, Decimal& d) {
  const u64 out = c & 1;  // odd significand: the interval's ends are excluded
  const u64 cb = c << 2, cbr = cb + 2;
  u64 cbl;
  int k;
  if (c != (u64(1) << 52)) {
    cbl = cb - 2;
    k = floorLog10Pow2(q);
  } else {  // a power of two: the interval below is half as wide
    cbl = cb - 1;
    k = floorLog10ThreeQuartersPow2(q);
  }
  if (-k > kMaxPow10) return false;
  const int h = q + floorLog2Pow10(-k) + 2;  // in [2, 8]: cb << h < 2^63
  const u128 g = kG[static_cast<size_t>(-k)];
  const u64 vb = roundToOdd(g, cb << h), vbl = roundToOdd(g, cbl << h), vbr = roundToOdd(g, cbr << h);
  const u64 s = vb >> 2;  // 4 v 10^-k has 16 or 17 digits
  u64 r;
  const u64 sp10 = 10 * (s / 10), tp10 = sp10 + 10;
  const bool upin = vbl + out <= sp10 << 2, wpin = (tp10 << 2) + out <= vbr;
  if (upin != wpin) {  // one digit fewer fits (§9.3)
    r = upin ? sp10 : tp10;
  } else {
    const u64 t = s + 1;
    const bool uin = vbl + out <= s << 2, win = (t << 2) + out <= vbr;
    if (uin != win) r = uin ? s : t;
    else r = (vb < 4 * s + 2 || (vb == 4 * s + 2 && (s & 1) == 0)) ? s : t;  // the closer, ties even
  }
  d.exponent = k;
  while (r % 10 == 0) r /= 10, ++d.exponent;
  d.digits = r;
  return true;
}

constexpr char kTwoDigits[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// x < 10^8 as 8 digits (leading zeros kept), in parallel lanes of one 64-bit word (the
/// 4-, 2- then 1-digit splits by reciprocal multiplications, D. Lemire's SWAR method).
void eightDigits(char* p, std::uint32_t x) {
  const u64 merged = (x / 10000) | (u64(x % 10000) << 32);
  const u64 top = ((merged * 10486) >> 20) & ((u64(0x7f) << 32) | 0x7f);  // / 100 per lane
  const u64 hundreds = ((merged - 100 * top) << 16) + top;
  u64 tens = ((hundreds * 103) >> 10) & ((u64(0xf) << 48) | (u64(0xf) << 32) | (u64(0xf) << 16) | 0xf);
  tens += (hundreds - 10 * tens) << 8;
  tens |= 0x3030303030303030;
  std::memcpy(p, &tens, 8);
}

constexpr u64 kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000,
                          1000000000, 10000000000, 100000000000, 1000000000000, 10000000000000,
                          100000000000000, 1000000000000000, 10000000000000000, 100000000000000000};

/// The number of decimal digits of d in [1, 10^17).
int digitCount(u64 d) {
  const int n = ((64 - __builtin_clzll(d)) * 1233) >> 12;  // floor(log10(2^bits)), low by <= 1
  return n + (d >= kPow10[n] ? 1 : 0);
}

/// Ryu's digits laid out as libstdc++'s to_chars lays them (floating_to_chars.cc, the "plain"
/// format): fixed when the exponent lies in [-(n + 3), 5] ([-3, 4] for one digit), else
/// d[.ddd]e±dd. Copies are of fixed sizes (cheap moves), into the slack of the caller's buffer.
char* layout(char* p, bool negative, const Decimal& d) {
  char buf[48];  // 17 digits at buf + 8, room around them for the fixed-size copies
  std::memset(buf, '0', 8);
  buf[8] = static_cast<char>('0' + d.digits / 10000000000000000);
  const u64 low16 = d.digits % 10000000000000000;
  eightDigits(buf + 9, static_cast<std::uint32_t>(low16 / 100000000));
  eightDigits(buf + 17, static_cast<std::uint32_t>(low16 % 100000000));
  std::memset(buf + 25, '0', 23);
  const int n = digitCount(d.digits), e = d.exponent;
  const char* const digits = buf + 25 - n;  // then '0's to the end of buf
  *p = '-';
  p += negative ? 1 : 0;
  const int one = n == 1 ? 1 : 0;
  if (e >= -(n + 3) + one && e <= 5 - one) {
    if (e >= 0) {  // the digits and up to 5 zeros
      std::memcpy(p, digits, 24);
      return p + n + e;
    }
    const int whole = n + e;
    if (whole > 0) {  // the point inside the digits
      std::memcpy(p, digits, 17);
      p[whole] = '.';
      std::memcpy(p + whole + 1, digits + whole, 17);
      return p + n + 1;
    }
    std::memcpy(p, "0.000", 5);  // 0.[up to 3 zeros]digits
    std::memcpy(p + 2 - whole, digits, 17);
    return p + 2 - whole + n;
  }
  p[0] = digits[0];
  p[1] = '.';
  std::memcpy(p + 2, digits + 1, 16);
  p += n > 1 ? n + 1 : 1;
  int x = e + n - 1;
  p[0] = 'e';
  p[1] = x < 0 ? '-' : '+';
  x = x < 0 ? -x : x;
  if (x >= 100) {
    p[2] = static_cast<char>('0' + x / 100);
    std::memcpy(p + 3, kTwoDigits + 2 * (x % 100), 2);
    return p + 5;
  }
  std::memcpy(p + 2, kTwoDigits + 2 * x, 2);
  return p + 4;
}

}  // namespace

char* writeShortest(char* p, double x) {
  u64 bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const int q = biased - 1075;
  if (biased != 0 && biased != 0x7ff && q <= 0) {
    const u64 c = (bits & ((u64(1) << 52) - 1)) | (u64(1) << 52);
    const bool negative = (bits >> 63) != 0;
    Decimal d;
    if (q > -53 && ((c >> -q) << -q) == c) {  // a whole number below 2^53: its own digits
      d.digits = c >> -q;
      d.exponent = 0;
      while (d.digits % 10 == 0) d.digits /= 10, ++d.exponent;
      return layout(p, negative, d);
    }
    if (toDecimal(c, q, d)) return layout(p, negative, d);
  }
  return std::to_chars(p, p + kShortestDoubleChars, x).ptr;
}

}  // namespace vizir
