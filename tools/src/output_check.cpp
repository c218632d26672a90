#include "output_check.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "cecbs/formats/atomic_write.hpp"

namespace cecbs::tools {

namespace {

// Which file a path names: its device and inode if it exists, else its
// absolute normal path. None for a stream (character device or FIFO).
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string path;
  auto operator<=>(const FileIdentity&) const = default;
};

std::optional<FileIdentity> identity(const std::string& path) {
  struct stat st {};
  FileIdentity id;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return std::nullopt;
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
    return id;
  }
  std::error_code ec;
  id.path = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
  return id;
}

std::string quoted(const NamedPath& p) {
  return p.what + " '" + p.path + "'";
}

}  // namespace

void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  struct Seen {
    const NamedPath* path;
    bool input;
  };
  std::map<FileIdentity, Seen> seen;  // the inputs that exist, then the outputs so far
  for (const NamedPath& in : inputs)
    if (const std::optional<FileIdentity> id = identity(in.path); id && id->exists)
      seen.emplace(*id, Seen{&in, true});
  for (const NamedPath& out : outputs) {
    if (out.path == "-") continue;
    try {
      check_output_path(out.path);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(out.what + ": " + e.what());
    }
    const std::optional<FileIdentity> id = identity(out.path);
    if (!id) continue;
    const auto [it, fresh] = seen.emplace(*id, Seen{&out, false});
    if (fresh) continue;
    if (it->second.input)
      throw std::invalid_argument(quoted(out) + " is the same file as " + quoted(*it->second.path) +
                                  ": refusing to overwrite an input");
    throw std::invalid_argument(quoted(out) + " and " + quoted(*it->second.path) +
                                " are the same file: give each output its own");
  }
}

}  // namespace cecbs::tools
