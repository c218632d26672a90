#pragma once
// The one way every output of cecbs is written (solutions, scenarios, SVG and
// HTML pictures): whole or not at all, and never through a planted link.

#include <string>
#include <string_view>

namespace cecbs {

// Writes `text` to `path`, by what `path` names now:
//  - nothing (in an existing folder), or a regular file: the text goes to a new
//    temporary file in the same folder (named as temporary_path says), created
//    exclusively with O_CREAT | O_EXCL | O_NOFOLLOW (a file or symbolic link
//    already at that name is never opened or followed; the next name is tried),
//    written, fsync'ed and renamed over `path`. Readers see the old file or the
//    new one, never a part; on failure `path` is left as it was and the
//    temporary file is removed. A new file gets mode 0666 minus the umask; a
//    replaced file keeps its permission bits.
//  - a symbolic link (or chain of them) to a regular file: the same, in the
//    folder of the file it leads to, which is replaced; the link stays.
//  - a character device or a FIFO (/dev/null, /dev/stdout on a terminal or a
//    pipe): opened without O_CREAT or O_TRUNC and written directly, never
//    renamed over. A FIFO blocks until it has a reader.
// Throws std::runtime_error "cannot write '<path>': <reason>" for an empty
// path, a path ending in '/', a directory, a socket or block device, a symbolic
// link to nothing, a missing or unwritable folder, or a failed write.
void write_file_atomically(const std::string& path, std::string_view text);

// Throws what write_file_atomically(path, ...) would throw for the reasons that
// can be seen without writing (all of the above but a failed write), so a long
// computation can refuse an output before it starts. Writes nothing.
void check_output_path(const std::string& path);

}  // namespace cecbs
