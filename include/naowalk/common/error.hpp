#pragma once
// The project's three error tiers (README.md, Architecture):
//  1. caller mistakes throw InputError with a message naming the thing and its value;
//  2. broken internal invariants abort through NAOWALK_INVARIANT (never assert());
//  3. expected numerical outcomes are returned as values (e.g. an IK status), not thrown.

#include <stdexcept>
#include <string>
#include <string_view>

namespace naowalk {

// A caller mistake: bad parameter, bad file, wrong size. what() is one line for the user.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws InputError "<name> must be <requirement>, got <value>" unless ok.
void RequireInput(bool ok, std::string_view name, std::string_view requirement, double value);

// Throws InputError "<name> must be finite, got <value>" for NaN or infinity.
void RequireFinite(std::string_view name, double value);

// A choice between two words: true for `first`, false for `second`; InputError
// "<name> must be <first> or <second>, got '<value>'" for anything else.
bool ChooseBetween(std::string_view name, std::string_view value, std::string_view first,
                   std::string_view second);

namespace detail {
[[noreturn]] void InvariantFailed(const char* condition, const char* message, const char* file,
                                  int line);
}  // namespace detail

}  // namespace naowalk

// Aborts with file, line and message when an internal invariant is broken. Always on.
#define NAOWALK_INVARIANT(condition, message)                                        \
  do {                                                                               \
    if (!(condition)) {                                                              \
      ::naowalk::detail::InvariantFailed(#condition, (message), __FILE__, __LINE__); \
    }                                                                                \
  } while (false)
