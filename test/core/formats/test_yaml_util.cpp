#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "yaml_util_internal.hpp"

#include "../../support/scratch_files.hpp"

using namespace cecbs;

namespace {

std::string read_error(const std::string& path, std::uint64_t max_bytes) {
  try {
    yaml_io::read_text_file(path, max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("read_text_file accepted " << path);
  return "";
}

}  // namespace

TEST_CASE("read_text_file reads a file up to its cap and refuses one byte more", "[yaml_util][limits]") {
  const std::filesystem::path dir = test::scratch_dir("test_yaml_util", "cap");
  const std::string path = (dir / "s.yaml").string();
  std::ofstream(path, std::ios::binary) << std::string(100, 'x');
  CHECK(yaml_io::read_text_file(path, 100) == std::string(100, 'x'));
  CHECK(read_error(path, 99) == path + ": the file is larger than the input limit of 99 bytes");
}

TEST_CASE("read_text_file stops at the cap on a device and on a pipe", "[yaml_util][limits]") {
  // /dev/zero never ends: only cap + 1 bytes may be read.
  CHECK(read_error("/dev/zero", 1 << 20) ==
        "/dev/zero: the file is larger than the input limit of 1048576 bytes (1 MiB)");
  // A FIFO whose writer sends more than the cap and would block on the rest.
  const std::filesystem::path dir = test::scratch_dir("test_yaml_util", "fifo");
  const std::string fifo = (dir / "pipe.yaml").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const pid_t writer = fork();
  REQUIRE(writer >= 0);
  if (writer == 0) {
    std::ofstream out(fifo, std::ios::binary);
    const std::string block(4096, 'a');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
    _exit(0);  // the reader closed its end
  }
  CHECK(read_error(fifo, 8192) == fifo + ": the file is larger than the input limit of 8192 bytes");
  int status = 0;
  CHECK(waitpid(writer, &status, 0) == writer);
}

TEST_CASE("the real cap applies to load_scenario", "[yaml_util][limits]") {
  CHECK_THROWS_WITH(load_scenario("/dev/zero"), "/dev/zero: the file is larger than the input limit of " +
                                                    std::to_string(limits::kMaxInputBytes) +
                                                    " bytes (64 MiB)");
}

TEST_CASE("expect_list_of_at_most names the count and the limit", "[yaml_util][limits]") {
  const yaml_io::YamlContext ctx("l.yaml");
  const YAML::Node list = yaml_io::load_document("[1, 2, 3]\n", ctx);
  CHECK_NOTHROW(yaml_io::expect_list_of_at_most(ctx, list, "agents", 3, "agents"));
  CHECK_THROWS_WITH(yaml_io::expect_list_of_at_most(ctx, list, "agents", 2, "agents"),
                    "l.yaml:1:1: agents: a list of 3 agents, more than the limit of 2");
}

TEST_CASE("an alias inside the node it names is stopped by the node budget", "[yaml_util][limits]") {
  // yaml-cpp registers an anchor before reading its content, so *x here is the list itself.
  const yaml_io::YamlContext ctx("loop.yaml");
  try {
    yaml_io::load_document("a: &x [*x, *x]\n", ctx);
    FAIL("a self-referential alias was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("YAML aliases expand the document to more than 100015 nodes"));
  }
}
