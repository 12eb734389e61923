naowalk_module(common SOURCES error.cpp sandbox.cpp PUBLIC Eigen3::Eigen)
