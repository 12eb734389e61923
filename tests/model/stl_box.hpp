#pragma once
// Test helper: writes an axis-aligned box centred on the origin as an ASCII STL file.

#include <array>
#include <fstream>
#include <string>

#include "naowalk/common/types.hpp"

namespace naowalk::testing {

inline void WriteStlBox(const std::string& path, const Vec3& half) {
  // Corner i has coordinate signs from its bits (x: bit 0, y: bit 1, z: bit 2).
  const auto corner = [&](int i) {
    return Vec3((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                (i & 4) ? half.z() : -half.z());
  };
  // Two triangles per face, counter-clockwise seen from outside.
  const std::array<std::array<int, 3>, 12> triangles = {{{0, 2, 3},
                                                         {0, 3, 1},  // -z
                                                         {4, 5, 7},
                                                         {4, 7, 6},  // +z
                                                         {0, 1, 5},
                                                         {0, 5, 4},  // -y
                                                         {2, 6, 7},
                                                         {2, 7, 3},  // +y
                                                         {0, 4, 6},
                                                         {0, 6, 2},  // -x
                                                         {1, 3, 7},
                                                         {1, 7, 5}}};  // +x
  std::ofstream out(path);
  out << "solid box\n";
  for (const auto& t : triangles) {
    const Vec3 a = corner(t[0]), b = corner(t[1]), c = corner(t[2]);
    const Vec3 n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n outer loop\n";
    for (const Vec3& v : {a, b, c}) {
      out << "  vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
    out << " endloop\nendfacet\n";
  }
  out << "endsolid box\n";
}

}  // namespace naowalk::testing
