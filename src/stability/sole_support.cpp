#include "naowalk/stability/sole_support.hpp"

#include "naowalk/common/error.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/polygon_distance.hpp"

namespace naowalk::stability {

SoleSupport SupportOfSoles(const std::array<Iso3, 2>& X_S_sole,
                           const std::array<bool, 2>& in_contact, const SoleOutline& outline) {
  std::array<Vec2, 8> corners;
  int count = 0;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const auto f = static_cast<std::size_t>(foot);
    if (!in_contact[f]) continue;
    for (double x : {outline.front, -outline.back}) {
      for (double y : {outline.YMax(foot), outline.YMin(foot)}) {
        corners[static_cast<std::size_t>(count++)] = (X_S_sole[f] * Vec3(x, y, 0.0)).head<2>();
      }
    }
  }
  SoleSupport support;
  support.size = GrahamScan(std::span<const Vec2>(corners.data(), static_cast<std::size_t>(count)),
                            support.hull_S);
  return support;
}

double SupportMargin(const SoleSupport& support, const Vec2& p_S) {
  NAOWALK_INVARIANT(support.size >= 3, "a sole support polygon has at least 3 vertices");
  return SignedDistanceToConvexPolygon(
      p_S, std::span<const Vec2>(support.hull_S.data(), static_cast<std::size_t>(support.size)));
}

}  // namespace naowalk::stability
