#include <catch2/catch.hpp>

#include "cecbs/core/status.hpp"

using namespace cecbs;

TEST_CASE("every status reads back from its name - only solved and solved_on_grid carry a plan", "[status]") {
  for (const Status s :
       {Status::Solved, Status::Timeout, Status::NodeLimit, Status::Infeasible, Status::Cancelled,
        Status::InvalidInput, Status::Error, Status::SolvedOnGrid, Status::Failed}) {
    INFO(to_string(s));
    CHECK(status_from_string(to_string(s)) == s);
    CHECK(has_plan(s) == (s == Status::Solved || s == Status::SolvedOnGrid));
  }
  CHECK_FALSE(status_from_string("sovled").has_value());
}
