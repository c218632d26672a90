// `cecbs settings`: the registry as a list, and as README.md's table.
#include <catch2/catch.hpp>

#include <string>

#include "../support/cecbs_run.hpp"
#include "cecbs/highlevel/settings_registry.hpp"

using namespace cecbs;

TEST_CASE("cecbs settings lists every setting with its flag and default", "[settings][cli]") {
  const test::CommandRun r = test::cecbs_run("settings");
  REQUIRE(r.status == 0);
  for (const SettingInfo& info : settings_registry()) {
    INFO(info.key);
    CHECK_THAT(r.out, Catch::Contains(info.key + " (" + info.flag() + "): "));
    CHECK_THAT(r.out, Catch::Contains("default " + info.default_text + ";"));
  }
  CHECK_THAT(r.out,
             Catch::Contains("threads (--threads): integer, 1 or 2; default 1; read by auto, cecbs, pp\n"));
}

TEST_CASE("cecbs settings --markdown prints the README's table", "[settings][cli]") {
  const test::CommandRun r = test::cecbs_run("settings --markdown");
  REQUIRE(r.status == 0);
  CHECK(r.out == settings_table_markdown());
}
