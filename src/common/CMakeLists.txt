naowalk_module(common SOURCES error.cpp DEPS Eigen3::Eigen)
