naowalk_module(stability
  SOURCES center_of_pressure.cpp convex_hull.cpp orientation.cpp polygon_distance.cpp
          sensor_positions.cpp sole_support.cpp stability_margin.cpp
  PUBLIC naowalk_common)
