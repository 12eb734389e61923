naowalk_module(common SOURCES error.cpp PUBLIC Eigen3::Eigen)
