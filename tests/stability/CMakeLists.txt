naowalk_module_test(stability
  SOURCES center_of_pressure_test.cpp convex_hull_test.cpp orientation_test.cpp
          polygon_distance_test.cpp sensor_positions_test.cpp sole_support_test.cpp
          stability_margin_test.cpp stability_in_sim_test.cpp
  DEPS naowalk_stability naowalk_sim naowalk_control naowalk_kinematics
       naowalk_allocation_counter)
