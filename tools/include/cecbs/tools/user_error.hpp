#pragma once
// Failures of a command in the user's terms. The readers throw InputError
// (file, line, field) and the commands' checks name their options; what else
// escapes a command on oversized input is the standard library's
// std::bad_alloc or std::length_error (a vector's reserve), whose text names
// nothing. user_error_message names the input and the stage for those.

#include <exception>
#include <string>
#include <string_view>

namespace cecbs::tools {

// The message for `e`, thrown while `stage` ("reading", "solving") was working
// on `input` (a path; "" when there is none):
//  - std::bad_alloc, std::length_error: "<input>: out of memory while <stage>
//    it: the input is too large for this machine (see Limits in README.md)";
//  - anything else (InputError names file, line and field; the commands' own
//    checks name their options): its what().
std::string user_error_message(const std::exception& e, const std::string& input, std::string_view stage);

}  // namespace cecbs::tools
