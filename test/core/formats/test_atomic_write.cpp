#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "../../support/scratch_files.hpp"
#include "atomic_write_internal.hpp"
#include "cecbs/formats/atomic_write.hpp"

using namespace cecbs;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir(const std::string& name) {
  return test::scratch_dir("test_atomic_write", name);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Both the check and the write refuse `path` with exactly `message`.
void require_refused(const std::string& path, const std::string& message) {
  INFO(path);
  CHECK_THROWS_WITH(check_output_path(path), message);
  CHECK_THROWS_AS(write_file_atomically(path, "text"), std::runtime_error);
  CHECK_THROWS_WITH(write_file_atomically(path, "text"), message);
}

}  // namespace

TEST_CASE("a new file and a replaced one are written whole, with nothing left beside them",
          "[atomic_write]") {
  const fs::path dir = scratch_dir("plain");
  const std::string path = (dir / "out.yaml").string();
  write_file_atomically(path, "first\n");
  CHECK(test::file_text(path) == "first\n");
  // A replaced file keeps its permission bits (a private file stays private).
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  write_file_atomically(path, "second, longer\n");
  CHECK(test::file_text(path) == "second, longer\n");
  CHECK(fs::status(path).permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  CHECK(test::entries(dir) == 1);
  // A new file gets 0666 minus the umask.
  const mode_t mask = ::umask(022);
  write_file_atomically((dir / "new.yaml").string(), "");
  ::umask(mask);
  CHECK(fs::status(dir / "new.yaml").permissions() == static_cast<fs::perms>(0644));
  CHECK(test::file_text(dir / "new.yaml").empty());
}

TEST_CASE("temporary names: the target's name, a random salt of 16 hex digits, the attempt",
          "[atomic_write]") {
  CHECK(atomic_write::temporary_path("d/out.svg", 0xabcULL, 0) == "d/out.svg.tmp-0000000000000abc-0");
  CHECK(atomic_write::temporary_path("d/out.svg", 0xfedcba9876543210ULL, 99) ==
        "d/out.svg.tmp-fedcba9876543210-99");
}

TEST_CASE("links planted at the temporary names are never followed: what they point to stays unchanged",
          "[atomic_write]") {
  const fs::path dir = scratch_dir("planted");
  const fs::path victim = dir / "victim.txt";
  write_text(victim, "precious\n");
  const std::string target = (dir / "plan.svg").string();
  write_text(target, "old picture\n");
  const std::uint64_t salt = 0x5eed;
  // Links at the first ten names, a regular file at the eleventh: the write skips all of them.
  for (int k = 0; k < 10; ++k) fs::create_symlink(victim, atomic_write::temporary_path(target, salt, k));
  write_text(atomic_write::temporary_path(target, salt, 10), "someone else's\n");
  atomic_write::write_with_salt(target, "new picture\n", salt);
  CHECK(test::file_text(target) == "new picture\n");
  CHECK(test::file_text(victim) == "precious\n");
  CHECK(test::file_text(atomic_write::temporary_path(target, salt, 10)) == "someone else's\n");
  for (int k = 0; k < 10; ++k) CHECK(fs::is_symlink(atomic_write::temporary_path(target, salt, k)));
  CHECK(test::entries(dir) == 2 + 11);  // victim, target and what was planted; no temporary left

  // Every name taken: a clear error, and neither the target nor the victim changes.
  for (int k = 11; k < atomic_write::kTemporaryAttempts; ++k)
    fs::create_symlink(victim, atomic_write::temporary_path(target, salt, k));
  CHECK_THROWS_WITH(atomic_write::write_with_salt(target, "newer picture\n", salt),
                    "cannot write '" + target +
                        "': all 100 temporary names beside it are taken (the first is '" +
                        atomic_write::temporary_path(target, salt, 0) + "')");
  CHECK(test::file_text(target) == "new picture\n");
  CHECK(test::file_text(victim) == "precious\n");
}

TEST_CASE("a link to a regular file: the file it leads to is replaced in its own folder, the link stays",
          "[atomic_write]") {
  const fs::path dir = scratch_dir("link");
  fs::create_directories(dir / "elsewhere");
  const fs::path real = dir / "elsewhere" / "plan.yaml";
  write_text(real, "old\n");
  const fs::path link = dir / "plan.yaml";
  fs::create_symlink(fs::path("elsewhere") / "plan.yaml", link);
  write_file_atomically(link.string(), "new\n");
  CHECK(fs::is_symlink(link));
  CHECK(test::file_text(real) == "new\n");
  CHECK(test::entries(dir) == 2);
  CHECK(test::entries(dir / "elsewhere") == 1);
}

TEST_CASE("character devices and FIFOs are written directly, never renamed over", "[atomic_write]") {
  write_file_atomically("/dev/null", "into the void\n");
  CHECK(fs::is_character_file("/dev/null"));
  check_output_path("/dev/null");

  const fs::path dir = scratch_dir("fifo");
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] { received = test::file_text(fifo); });
  write_file_atomically(fifo.string(), "through the pipe\n");
  reader.join();
  CHECK(received == "through the pipe\n");
  CHECK(fs::is_fifo(fifo));
  CHECK(test::entries(dir) == 1);
}

TEST_CASE("outputs that cannot be written are refused with the path and the reason, before writing",
          "[atomic_write][errors]") {
  const fs::path dir = scratch_dir("refused");
  require_refused("", "cannot write '': the path is empty");
  require_refused((dir / "sub/").string(),
                  "cannot write '" + (dir / "sub/").string() + "': the path ends in '/' (it names a folder)");
  // A directory, even one that could be renamed over (an empty one), stays a directory.
  fs::create_directories(dir / "empty_folder");
  require_refused((dir / "empty_folder").string(),
                  "cannot write '" + (dir / "empty_folder").string() + "': it is a directory");
  CHECK(fs::is_directory(dir / "empty_folder"));
  const fs::path dangling = dir / "dangling.yaml";
  fs::create_symlink(dir / "nowhere.yaml", dangling);
  require_refused(dangling.string(), "cannot write '" + dangling.string() +
                                         "': it is a symbolic link to a file that does not exist");
  CHECK(!fs::exists(dir / "nowhere.yaml"));
  const fs::path missing = dir / "no" / "such" / "plan.yaml";
  require_refused(missing.string(), "cannot write '" + missing.string() + "': its folder '" +
                                        (dir / "no" / "such").string() + "' does not exist");
  write_text(dir / "file", "a file\n");
  require_refused((dir / "file" / "plan.yaml").string(), "cannot write '" +
                                                             (dir / "file" / "plan.yaml").string() + "': '" +
                                                             (dir / "file").string() + "' is not a folder");
  CHECK(test::file_text(dir / "file") == "a file\n");

  const fs::path socket_path = dir / "socket";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, socket_path.c_str(), sizeof address.sun_path - 1);
  REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  require_refused(socket_path.string(), "cannot write '" + socket_path.string() +
                                            "': it is neither a regular file nor a character device or FIFO");
  CHECK(fs::is_socket(socket_path));
  ::close(fd);
  CHECK(test::entries(dir) == 4);  // empty_folder, dangling.yaml, file, socket
}
