# Run by cmake -P after lcm-gen writes the C++ headers (HEADERS: a ;-list of them). lcm-gen's
# string decoder checks only that a string's length is not larger than the bytes left, then takes
# length - 1 characters: a corrupt length of 0 makes it throw std::length_error, and one of
# INT_MIN overflows (undefined behaviour) into a read of 2 GB past the message. Every such check
# is widened to refuse a length below 1 (the NUL an encoded string always carries), so that
# decode() returns -1 as for any other corrupt message. A header whose string reads are not all
# guarded after the rewrite (a new lcm-gen writing them differently) stops the build.
foreach(header IN LISTS HEADERS)
  file(READ "${header}" text)
  string(REGEX REPLACE "if\\((__[A-Za-z0-9_]+) > maxlen - pos\\) return -1;"
         "if(\\1 < 1 || \\1 > maxlen - pos) return -1;" text "${text}")
  string(REGEX MATCHALL "\\.assign\\(\\(\\(const char\\*\\)buf\\)" reads "${text}")
  string(REGEX MATCHALL "if\\(__[A-Za-z0-9_]+ < 1 \\|\\| __[A-Za-z0-9_]+ > maxlen - pos\\)" guards
         "${text}")
  list(LENGTH reads read_count)
  list(LENGTH guards guard_count)
  if(NOT read_count EQUAL guard_count)
    message(FATAL_ERROR "${header}: ${read_count} string reads but ${guard_count} guarded lengths; "
                        "lcm-gen's decoder changed, update harden_decoders.cmake")
  endif()
  file(WRITE "${header}" "${text}")
endforeach()
