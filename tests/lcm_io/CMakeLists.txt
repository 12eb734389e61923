naowalk_module_test(lcm_io
  SOURCES
    fan_out_publisher_test.cpp
    lcm_publisher_test.cpp
    log_file_publisher_test.cpp
    log_reader_test.cpp
    memory_publisher_test.cpp
    publisher_test.cpp
  DEPS naowalk_lcm_io)
