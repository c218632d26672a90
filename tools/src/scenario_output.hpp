#pragma once
// Private to the commands that write scenarios or numbers (bound, generate,
// import): one way to print a number and one way to write a file.

#include <string>

namespace cecbs::tools {

// Writes `text` to `path` with write_file_atomically (cecbs/formats/atomic_write.hpp),
// so a failed run never leaves half a file; "-" writes to stdout. Throws
// std::runtime_error naming the path and the reason.
void write_text_file(const std::string& path, const std::string& text);

// write_text_file for a scenario's YAML (generate, import), refusing with
// std::runtime_error a text longer than the scenario reader accepts
// (limits::kMaxInputBytes), so that no command writes a scenario cecbs cannot
// read back.
void write_scenario_file(const std::string& path, const std::string& yaml);

}  // namespace cecbs::tools
