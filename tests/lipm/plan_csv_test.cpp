#include "naowalk/lipm/plan_csv.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::Vec3;
using naowalk::lipm::PlanCsvHeader;
using naowalk::lipm::WalkParams;
using naowalk::lipm::WalkPlan;
using naowalk::lipm::WalkSample;
using naowalk::lipm::WritePlanCsv;

namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

std::vector<std::vector<std::string>> Rows(const WalkPlan& plan, double rate) {
  std::ostringstream out;
  WritePlanCsv(plan, rate, out);
  std::istringstream in(out.str());
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(Split(line));
  return rows;
}

// Field i as a number, compared with the expected value at the CSV's 10 significant digits.
bool Matches(const std::string& field, double expected) {
  return std::abs(std::stod(field) - expected) <= 1e-9 * (1e-9 + std::abs(expected));
}

}  // namespace

TEST_CASE("The CSV header starts with the trajectory columns", "[lipm]") {
  const std::string header(PlanCsvHeader());
  CHECK(header.rfind("t,step,phase,support,torso_x,torso_y,torso_z,swing_x,swing_y,swing_z,", 0) ==
        0);
  CHECK(Split(header).size() == 25);
}

TEST_CASE("The CSV has one row per sample, each equal to WalkPlan::Sample", "[lipm]") {
  WalkParams params;
  params.steps = 4;
  const WalkPlan plan(params);
  for (double rate : {50.0, 7.0}) {
    const auto rows = Rows(plan, rate);
    REQUIRE(rows.size() >= 3);
    CHECK(rows[0] == Split(std::string(PlanCsvHeader())));
    double previous_t = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto& row = rows[i];
      REQUIRE(row.size() == 25);
      const double t = std::stod(row[0]);
      INFO("rate " << rate << " row " << i << " t " << t);
      // Grid rows at (i - 1) / rate; the last row is the end of the walk.
      const double t_exact =
          i + 1 < rows.size() ? static_cast<double>(i - 1) / rate : plan.Duration();
      REQUIRE(Matches(row[0], t_exact));
      if (i > 1) {
        REQUIRE(t > previous_t);
        REQUIRE(t - previous_t <= 1 / rate + 1e-9);
      }
      previous_t = t;
      const WalkSample s = plan.Sample(t_exact);
      REQUIRE(std::stoi(row[1]) == s.step);
      REQUIRE(row[2] == Name(s.phase));
      REQUIRE(row[3] == naowalk::Name(s.support));
      const Vec3 columns[] = {s.p_W_torso,   s.p_W_swing, s.v_W_torso, s.v_W_swing,
                              s.p_W_support, s.p_S_torso, s.p_S_swing};
      for (int c = 0; c < 7; ++c) {
        for (int k = 0; k < 3; ++k) {
          REQUIRE(Matches(row[static_cast<std::size_t>(4 + 3 * c + k)], columns[c](k)));
          REQUIRE(row[static_cast<std::size_t>(4 + 3 * c + k)] != "-0");
        }
      }
    }
  }
}

TEST_CASE("A bad sample rate is rejected by message", "[lipm]") {
  const WalkPlan plan{WalkParams{}};
  std::ostringstream out;
  REQUIRE_THROWS_MATCHES(WritePlanCsv(plan, 0, out), InputError,
                         Catch::Message("rate must be in (0, 10000] Hz, got 0"));
  REQUIRE_THROWS_MATCHES(WritePlanCsv(plan, 20000, out), InputError,
                         Catch::Message("rate must be in (0, 10000] Hz, got 20000"));
  REQUIRE_THROWS_MATCHES(WritePlanCsv(plan, std::numeric_limits<double>::quiet_NaN(), out),
                         InputError, Catch::Message("rate must be finite, got nan"));
}
