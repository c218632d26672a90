#include "cecbs/formats/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>

#include "atomic_write_internal.hpp"

namespace fs = std::filesystem;

namespace cecbs {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write '" + path + "': " + reason);
}

std::string errno_text(int error) {
  return std::generic_category().message(error);
}

// What an output path names, and the file a write creates or replaces.
struct Target {
  enum class Kind { File, Stream } kind = Kind::File;
  std::string file;  // Kind::File: the regular file to create or replace
  mode_t mode = 0;   // its permission bits, when it exists
  bool exists = false;
};

std::string folder_of(const std::string& file) {
  const fs::path folder = fs::path(file).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

void check_folder(const std::string& path, const std::string& folder) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    const int error = errno;
    fail(path, error == ENOENT ? "its folder '" + folder + "' does not exist"
                               : "its folder '" + folder + "': " + errno_text(error));
  }
  if (!S_ISDIR(st.st_mode)) fail(path, "'" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;
    fail(path, "its folder '" + folder + "' is not writable: " + errno_text(error));
  }
}

Target classify(const std::string& path) {
  if (path.empty()) fail(path, "the path is empty");
  if (fs::path(path).filename().empty()) fail(path, "the path ends in '/' (it names a folder)");
  Target target;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    struct stat link {};
    if (error == ENOENT && ::lstat(path.c_str(), &link) == 0)
      fail(path, "it is a symbolic link to a file that does not exist");
    if (error != ENOENT && error != ENOTDIR) fail(path, errno_text(error));
    target.file = path;
    check_folder(path, folder_of(path));
    return target;
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    if (::access(path.c_str(), W_OK) != 0) {
      const int error = errno;
      fail(path, errno_text(error));
    }
    target.kind = Target::Kind::Stream;
    return target;
  }
  if (S_ISDIR(st.st_mode)) fail(path, "it is a directory");
  if (!S_ISREG(st.st_mode)) fail(path, "it is neither a regular file nor a character device or FIFO");
  // A link is followed to the file it leads to; that file is replaced in its own folder.
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) fail(path, "cannot resolve it: " + ec.message());
  target.file = real.string();
  target.mode = st.st_mode & 07777;
  target.exists = true;
  check_folder(path, folder_of(target.file));
  return target;
}

bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = EIO;
    if (n <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void write_stream(const std::string& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(path, errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    ::close(fd);
    fail(path, "it changed into another kind of file while being opened");
  }
  const bool written = write_all(fd, text);
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;
  if (!written) fail(path, "writing failed: " + errno_text(write_error));
  if (!closed) fail(path, "closing failed: " + errno_text(errno));
}

// Creates the first of the temporary names that is free; never opens what is there.
int create_temporary(const std::string& path, const Target& target, std::uint64_t salt, std::string& tmp) {
  for (int k = 0; k < atomic_write::kTemporaryAttempts; ++k) {
    tmp = atomic_write::temporary_path(target.file, salt, k);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    const int error = errno;
    if (error != EEXIST) fail(path, "cannot create the temporary file '" + tmp + "': " + errno_text(error));
  }
  fail(path, "all " + std::to_string(atomic_write::kTemporaryAttempts) +
                 " temporary names beside it are taken (the first is '" +
                 atomic_write::temporary_path(target.file, salt, 0) + "')");
}

void write_replacing(const std::string& path, const Target& target, std::string_view text,
                     std::uint64_t salt) {
  std::string tmp;
  const int fd = create_temporary(path, target, salt, tmp);
  bool ok = !target.exists || ::fchmod(fd, target.mode) == 0;
  ok = ok && write_all(fd, text) && ::fsync(fd) == 0;
  int error = ok ? 0 : errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    error = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    fail(path, "writing the temporary file '" + tmp + "' failed: " + errno_text(error));
  }
  if (::rename(tmp.c_str(), target.file.c_str()) != 0) {
    const int rename_error = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot rename the temporary file '" + tmp + "' over it: " + errno_text(rename_error));
  }
}

}  // namespace

namespace atomic_write {

std::string temporary_path(const std::string& file, std::uint64_t salt, int k) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(salt));
  return file + ".tmp-" + hex + "-" + std::to_string(k);
}

void write_with_salt(const std::string& path, std::string_view text, std::uint64_t salt) {
  const Target target = classify(path);
  if (target.kind == Target::Kind::Stream)
    write_stream(path, text);
  else
    write_replacing(path, target, text, salt);
}

}  // namespace atomic_write

void write_file_atomically(const std::string& path, std::string_view text) {
  std::random_device device;
  const std::uint64_t salt = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  atomic_write::write_with_salt(path, text, salt);
}

void check_output_path(const std::string& path) {
  classify(path);
}

}  // namespace cecbs
