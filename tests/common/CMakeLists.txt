naowalk_module_test(common SOURCES error_test.cpp sandbox_test.cpp DEPS naowalk_common)
