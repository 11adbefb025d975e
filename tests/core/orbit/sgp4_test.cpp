// SGP4 against the verification set of VCHK (AIAA 2006-6753): the element sets of SGP4-VER.TLE
// (each line 2 followed by start, stop and step in minutes) and the TEME states that Vallado's C++
// printed for them (tcppver.out), both read where Debian's python3-sgp4 installs them
// (scripts/setup.sh; never copied here). The times are generated as the package's own test does
// (sgp4/tests.py generate_satellite_output): 0, then start..stop by step, then stop if missed; a
// case stops at its first error, which must be the error the package's test expects.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/orbit/sgp4.hpp"
#include "core/orbit/tle.hpp"

namespace vizir {
namespace {

std::string dataDir() {
#ifdef VIZIR_SGP4_DATA_DIR
  return VIZIR_SGP4_DATA_DIR;
#else
  return std::string();
#endif
}

struct Case {
  std::string line1, line2;
  double start = 0, stop = 0, step = 0;
};

struct Reference {
  std::string satnum;
  std::vector<std::array<double, 7>> rows;  // tsince, r (km), v (km/s)
};

std::vector<Case> readCases(const std::string& path) {
  std::ifstream in(path);
  std::vector<Case> out;
  std::string l, l1;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.rfind("1 ", 0) == 0) {
      l1 = l;
    } else if (l.rfind("2 ", 0) == 0 && !l1.empty()) {
      Case c;
      c.line1 = l1.substr(0, 69);
      c.line2 = l.substr(0, 69);
      std::istringstream(l.substr(69)) >> c.start >> c.stop >> c.step;
      out.push_back(c);
      l1.clear();
    }
  }
  return out;
}

std::vector<Reference> readReference(const std::string& path) {
  std::ifstream in(path);
  std::vector<Reference> out;
  std::string l;
  while (std::getline(in, l)) {
    if (l.find("xx") != std::string::npos) {
      out.push_back({l.substr(0, l.find(' ')), {}});
      continue;
    }
    std::istringstream s(l);
    std::array<double, 7> row{};
    bool ok = true;
    for (double& x : row) ok = ok && static_cast<bool>(s >> x);
    if (ok && !out.empty()) out.back().rows.push_back(row);
  }
  return out;
}

class Sgp4Verification : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string dir = dataDir();
    ASSERT_FALSE(dir.empty()) << "SGP4-VER.TLE not found: install python3-sgp4 (scripts/setup.sh) and reconfigure";
    cases_ = readCases(dir + "/SGP4-VER.TLE");
    refs_ = readReference(dir + "/tcppver.out");
    ASSERT_EQ(cases_.size(), 33u);
    ASSERT_EQ(refs_.size(), cases_.size());
  }
  std::vector<Case> cases_;
  std::vector<Reference> refs_;
};

TEST_F(Sgp4Verification, ChecksumsBrokenExactlyWhereTheSetBreaksThem) {
  // The set's cases 33333-33335 are hand-edited copies whose checksums were left as they were
  // (sgp4/tests.py test_tle_export: 33333 both lines, 33334 line 1, 33335 both lines).
  std::map<std::string, std::string> broken;
  for (const Case& c : cases_) {
    std::string lines;
    if (tleChecksum(c.line1) != c.line1[68] - '0') lines += "1";
    if (tleChecksum(c.line2) != c.line2[68] - '0') lines += "2";
    if (!lines.empty()) broken[c.line1.substr(2, 5)] = lines;
    if (lines.empty()) {
      EXPECT_NO_THROW(parseTle(c.line1, c.line2)) << c.line1;
    } else {
      try {
        parseTle(c.line1, c.line2);
        ADD_FAILURE() << "accepted " << c.line1;
      } catch (const TleError& e) {
        EXPECT_EQ(e.line(), lines[0] - '0');
        EXPECT_EQ(e.column(), 69);
      }
    }
  }
  const std::map<std::string, std::string> expected{{"33333", "12"}, {"33334", "1"}, {"33335", "12"}};
  EXPECT_EQ(broken, expected);
}

TEST_F(Sgp4Verification, WholeSetAgainstVallado) {
  std::vector<int> errors;
  double worst_r_m = 0.0, worst_v_m_s = 0.0;
  std::string worst_at;
  size_t rows = 0, deep = 0;
  TleParseOptions lenient;
  lenient.check_checksum = false;
  for (size_t k = 0; k < cases_.size(); ++k) {
    const Case& c = cases_[k];
    const Reference& ref = refs_[k];
    ASSERT_EQ(std::stoi(c.line1.substr(2, 5)), std::stoi(ref.satnum));
    const Tle tle = parseTle(c.line1, c.line2, lenient);
    const Sgp4 sgp4(sgp4Elements(tle));
    deep += sgp4.deepSpace() ? 1 : 0;
    std::vector<std::array<double, 7>> mine;
    bool failed = false;
    auto at = [&](double t) {
      const Sgp4State s = sgp4.propagate(t);
      if (s.error != Sgp4Error::None) {
        errors.push_back(static_cast<int>(s.error));
        failed = true;
        return;
      }
      mine.push_back({t, s.r_teme_km.x(), s.r_teme_km.y(), s.r_teme_km.z(), s.v_teme_km_s.x(),
                      s.v_teme_km_s.y(), s.v_teme_km_s.z()});
    };
    if (sgp4.initError() != Sgp4Error::None && sgp4.initError() != Sgp4Error::Decayed) {
      // Vallado's program printed the previous case's line here: nothing to compare.
      errors.push_back(static_cast<int>(sgp4.initError()));
      EXPECT_EQ(ref.rows.size(), 1u) << ref.satnum;
      continue;
    }
    at(0.0);
    double t = c.start;
    for (; !failed && t <= c.stop; t += c.step) {
      if (t == 0.0 && c.start == 0.0) continue;
      at(t);
    }
    if (!failed && t - c.stop < c.step - 1e-6) at(c.stop);
    ASSERT_EQ(mine.size(), ref.rows.size()) << "case " << ref.satnum;
    for (size_t i = 0; i < mine.size(); ++i) {
      EXPECT_NEAR(mine[i][0], ref.rows[i][0], 5e-9);  // printed with 8 decimals
      Eigen::Vector3d dr, dv;
      for (int j = 0; j < 3; ++j) {
        dr[j] = (mine[i][1 + j] - ref.rows[i][1 + j]) * 1e3;
        dv[j] = (mine[i][4 + j] - ref.rows[i][4 + j]) * 1e3;
      }
      if (dr.norm() > worst_r_m) {
        worst_r_m = dr.norm();
        worst_at = ref.satnum + " at " + std::to_string(mine[i][0]) + " min";
      }
      worst_v_m_s = std::max(worst_v_m_s, dv.norm());
      EXPECT_LT(dr.norm(), 1e-3) << "case " << ref.satnum << " at " << mine[i][0] << " min";
      EXPECT_LT(dv.norm(), 1e-6 * 1e3) << "case " << ref.satnum << " at " << mine[i][0] << " min";
    }
    rows += mine.size();
  }
  // sgp4/tests.py run_satellite_against_tcppver: 22312 and 28350 (mean e), 28872 and 29141
  // (decayed), 33333 (semi-latus rectum), 33334 (perturbed e at the epoch), 20413 at 1844345 min
  // (decayed).
  EXPECT_EQ(errors, (std::vector<int>{1, 1, 6, 6, 4, 3, 6}));
  EXPECT_GT(deep, 15u);
  EXPECT_EQ(rows, 700u - 33u - 1u);  // every printed state but the headers and 33334's copy
  std::printf("SGP4 verification: %zu states, worst |dr| = %.3g m (%s), worst |dv| = %.3g m/s\n", rows,
              worst_r_m, worst_at.c_str(), worst_v_m_s);
}

TEST(Tle, FieldErrorsNameLineAndColumn) {
  const std::string l1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
  const std::string l2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";
  EXPECT_NO_THROW(parseTle(l1, l2));
  auto where = [&](std::string a, std::string b) {
    try {
      parseTle(a, b, TleParseOptions{false});
    } catch (const TleError& e) {
      return std::to_string(e.line()) + ":" + std::to_string(e.column());
    }
    return std::string("accepted");
  };
  std::string bad = l2;
  bad[10] = 'x';  // inclination
  EXPECT_EQ(where(l1, bad), "2:11");
  bad = l2;
  bad[2] = '9';  // satellite number differs from line 1's
  EXPECT_EQ(where(l1, bad), "2:3");
  bad = l1;
  bad[23] = '5';  // epoch without its decimal point
  EXPECT_EQ(where(bad, l2), "1:24");
  bad = l1;
  bad[59] = '*';  // B* exponent sign
  EXPECT_EQ(where(bad, l2), "1:60");
  EXPECT_EQ(where(l1.substr(0, 60), l2), "1:61");
  EXPECT_EQ(where(l1, l2 + " "), "2:70");
  bad = l2;
  bad.replace(8, 8, "190.0000");  // inclination beyond 180
  EXPECT_EQ(where(l1, bad), "2:9");
  bad = l1;
  bad[68] = '0';
  try {
    parseTle(bad, l2);
    ADD_FAILURE();
  } catch (const TleError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 69);
    EXPECT_NE(std::string(e.what()).find("checksum 0"), std::string::npos) << e.what();
  }
}

TEST(Tle, EpochAndUnits) {
  const Tle t = parseTle("1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753",
                         "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667");
  EXPECT_EQ(t.epoch_year, 2000);
  EXPECT_NEAR(t.bstar_per_er, 0.28098e-4, 1e-18);
  EXPECT_NEAR(t.e, 0.1859667, 1e-15);
  // 2000 day 179.78495062 = 2000-06-27 18:50:19.733568 UTC (tcppver.out prints 2000 6 28 0:50
  // at +360 min): JD 2451723.28495062.
  const JulianDate2 jd = tleEpochUtc(t);
  EXPECT_NEAR(jd.jd1 + jd.jd2, 2451723.28495062, 1e-9);
}

}  // namespace
}  // namespace vizir
