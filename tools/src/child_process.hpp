#pragma once
// Private to the tools: a program run as a child process that reads what we
// write to its standard input -- started with posix_spawn and an argument
// vector, never through a shell, so no file name is ever parsed as a command.

#include <sys/types.h>

#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace cecbs::tools {

// The first executable regular file `name` in the folders of $PATH (or of
// "/usr/local/bin:/usr/bin:/bin" when PATH is unset), as execvp looks.
std::optional<std::string> find_program(const std::string& name);

class ChildWithInput {
 public:
  // Starts `program` (an absolute path) with `args` (args[0] is its name),
  // its stdin a pipe, stdout and stderr ours. Throws std::runtime_error if it
  // cannot be started. SIGPIPE is ignored while the child runs, so a child that
  // exits early makes write() fail instead of killing us.
  ChildWithInput(const std::string& program, const std::vector<std::string>& args);
  ~ChildWithInput();  // closes the pipe and waits for the child if finish() was not called
  ChildWithInput(const ChildWithInput&) = delete;
  ChildWithInput& operator=(const ChildWithInput&) = delete;

  // Writes all `size` bytes to the child's stdin; false if the child closed it.
  bool write(const void* data, std::size_t size);

  // Closes the child's stdin and waits for it: its exit status, or 128 + the
  // signal that ended it.
  int finish();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  struct sigaction old_sigpipe_ {};
};

}  // namespace cecbs::tools
