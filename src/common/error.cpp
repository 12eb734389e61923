#include "naowalk/common/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace naowalk {

namespace {
std::string FormatValue(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}
}  // namespace

void RequireInput(bool ok, std::string_view name, std::string_view requirement, double value) {
  if (ok) return;
  throw InputError(std::string(name) + " must be " + std::string(requirement) + ", got " +
                   FormatValue(value));
}

void RequireFinite(std::string_view name, double value) {
  RequireInput(std::isfinite(value), name, "finite", value);
}

bool ChooseBetween(std::string_view name, std::string_view value, std::string_view first,
                   std::string_view second) {
  if (value == first) return true;
  if (value == second) return false;
  throw InputError(std::string(name) + " must be " + std::string(first) + " or " +
                   std::string(second) + ", got '" + std::string(value) + "'");
}

namespace detail {
void InvariantFailed(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "naowalk: internal error at %s:%d: %s (%s)\n", file, line, message,
               condition);
  std::abort();
}
}  // namespace detail

}  // namespace naowalk
