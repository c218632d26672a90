#pragma once
// Private to the commands: the outputs of a command checked before it reads or
// computes anything, so that a long search never ends in "cannot write", and an
// output never replaces one of the command's inputs.

#include <string>
#include <vector>

namespace cecbs::tools {

// A path and what it is to the user: an option ("-o", "--svg") or an input
// ("the scenario"), as error messages name it.
struct NamedPath {
  std::string what;
  std::string path;
};

// Throws std::invalid_argument, naming the option and the path, if
//  - an output cannot be written (check_output_path of formats/atomic_write.hpp:
//    empty, a directory, a socket, a link to nothing, a missing or unwritable
//    folder, ...);
//  - an output that is a regular file is the same file as an input (same device
//    and inode, so hard links and links to it count too);
//  - two outputs would be the same file (the same device and inode, or the same
//    path once made absolute and normal when it does not exist yet).
// Character devices and FIFOs (/dev/null, /dev/stdout on a terminal) are
// streams, not files: they may be given more than once, and are never inputs.
// "-" (stdout, where a command allows it) is not checked.
void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

}  // namespace cecbs::tools
