#pragma once
// Minimal RFC 4180 CSV fields: quoted when they hold a comma, quote or newline.

#include <string>
#include <vector>

namespace cecbs::tools {

// One line, fields joined by commas, terminated by '\n'.
std::string csv_line(const std::vector<std::string>& fields);
// Splits one line (without its newline) into fields, undoing the quoting.
std::vector<std::string> parse_csv_line(const std::string& line);

}  // namespace cecbs::tools
