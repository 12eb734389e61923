// Writes the sample walk log (sample_walk_log.hpp) to the path given, for the Python and Java
// checks of the generated types. Usage: lcm_io_write_sample_log OUT.lcmlog CYCLES
#include <cstdlib>
#include <iostream>
#include <string>

#include "naowalk/lcm_io/log_file_publisher.hpp"
#include "sample_walk_log.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: lcm_io_write_sample_log OUT.lcmlog CYCLES\n";
    return 2;
  }
  naowalk::lcm_io::LogFilePublisher log(argv[1]);
  naowalk::testing::PublishSampleWalk(log, std::atoi(argv[2]));
  return 0;
}
