#include "naowalk/control/zmp_preview.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "naowalk/common/error.hpp"

namespace naowalk::control {
namespace {

// Runs `seconds` of preview control on a reference given as a function of time.
template <typename Reference>
std::vector<CartTableState> Run(const ZmpPreview& preview, Reference reference, double seconds) {
  const ZmpPreviewOptions& o = preview.Options();
  const int steps = static_cast<int>(std::lround(seconds / o.period_s));
  std::vector<double> window(static_cast<std::size_t>(o.preview_samples));
  CartTableState state;
  std::vector<CartTableState> states{state};
  for (int k = 0; k < steps; ++k) {
    for (int j = 0; j < o.preview_samples; ++j) window[j] = reference((k + 1 + j) * o.period_s);
    preview.Step(state, window);
    states.push_back(state);
  }
  return states;
}

TEST_CASE("preview control settles the ZMP and the CoM on a constant reference", "[control]") {
  const ZmpPreview preview(ZmpPreviewOptions{});
  const auto states = Run(
      preview, [](double) { return 0.05; }, 4.0);
  const CartTableState& last = states.back();
  CHECK(std::abs(preview.Zmp(last.x) - 0.05) < 1e-4);
  CHECK(std::abs(last.x(0) - 0.05) < 1e-4);
  CHECK(std::abs(last.x(1)) < 1e-4);
}

TEST_CASE("preview control moves the CoM before a ZMP step and tracks it after", "[control]") {
  ZmpPreviewOptions options;
  options.period_s = 0.02;
  options.preview_samples = 50;
  const ZmpPreview preview(options);
  const auto reference = [](double t) { return t < 1.0 ? 0.0 : 0.1; };
  const auto states = Run(preview, reference, 3.0);
  // Anticipation: the CoM has left 0 before the step (the cart moves against it first, as the
  // ZMP must move ahead of the step to accelerate the mass toward it).
  const CartTableState& before = states[static_cast<std::size_t>(0.96 / 0.02)];
  CHECK(std::abs(before.x(0)) > 1e-3);
  CHECK(std::abs(before.x(1)) > 1e-3);
  // After it the ZMP follows within 2 mm and the CoM comes to rest over it.
  double largest = 0.0;
  for (std::size_t k = static_cast<std::size_t>(1.5 / 0.02); k < states.size(); ++k) {
    largest = std::max(largest, std::abs(preview.Zmp(states[k].x) - 0.1));
  }
  CHECK(largest < 2e-3);
  CHECK(std::abs(states.back().x(0) - 0.1) < 1e-3);
}

TEST_CASE("preview gains: the first preview gain is minus the integral gain, and they fade",
          "[control]") {
  const ZmpPreview preview(ZmpPreviewOptions{});
  const std::vector<double>& gd = preview.PreviewGains();
  CHECK(gd.front() == -preview.IntegralGain());
  CHECK(std::abs(gd.back()) < 0.02 * std::abs(gd.front()));  // 1 s ahead matters little
  CHECK(preview.IntegralGain() > 0.0);
}

TEST_CASE("preview options out of range are refused by name", "[control]") {
  ZmpPreviewOptions options;
  options.zc = -0.3;
  CHECK_THROWS_WITH(ZmpPreview(options), Catch::Contains("preview zc must be > 0"));
  options = {};
  options.preview_samples = 1;
  CHECK_THROWS_WITH(ZmpPreview(options), Catch::Contains("preview samples must be >= 2"));
}

}  // namespace
}  // namespace naowalk::control
