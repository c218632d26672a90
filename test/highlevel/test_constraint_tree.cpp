#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "constraint_tree.hpp"

using namespace cecbs;

namespace {

std::shared_ptr<const PlannedPath> straight(Vec2 a, Vec2 b) {
  auto p = std::make_shared<PlannedPath>();
  p->trajectory = std::make_shared<const Trajectory>(Trajectory::from_polyline({a, b}, 1.0));
  p->raw_path = {a, b};
  p->cost = p->trajectory->length();
  return p;
}

Constraint on(int agent, int other, double t_from) {
  Constraint c;
  c.agent = agent;
  c.other = other;
  c.path = Trajectory({{Vec2(0, 0), t_from}});
  c.t_from = t_from;
  c.t_to = t_from + 1.0;
  c.radius = 2.0;
  return c;
}

}  // namespace

// Three agents on parallel lines; the tree changes agent 1 twice and agent 2 once:
//   root --(a1: c0)--> n1 --(a1: c1)--> n2 --(a2: c2)--> n3
TEST_CASE("constraint tree: nodes share what they did not change", "[constraint_tree]") {
  std::vector<std::shared_ptr<const PlannedPath>> plans{straight({0, 0}, {10, 0}), straight({0, 5}, {10, 5}),
                                                        straight({0, 10}, {10, 10})};
  const auto p0 = plans[0];
  const auto root = CtNode::root(0, plans, 2);
  CHECK(root->cost() == Approx(30.0));
  CHECK(root->changed_agent() == -1);
  CHECK_FALSE(root->added_constraint().has_value());

  const auto a1 = straight({0, 5}, {20, 5});
  const auto n1 = CtNode::child(root, 1, on(1, 0, 1.0), a1, 1);
  const auto n2 = CtNode::child(n1, 2, on(1, 2, 2.0), straight({0, 5}, {12, 5}), 1);
  const auto n3 = CtNode::child(n2, 3, on(2, 1, 3.0), straight({0, 10}, {14, 10}), 0);

  // Unchanged agents are the very same objects as in the root.
  CHECK(n3->plan(0).get() == p0.get());
  CHECK(n1->plan(2).get() == plans[2].get());
  CHECK(n2->plan(2).get() == plans[2].get());
  CHECK(n1->plan(1).get() == a1.get());
  CHECK(n3->plan(1).get() == n2->plan(1).get());
  // Sum of costs with the changed lengths swapped in.
  CHECK(n1->cost() == Approx(40.0));
  CHECK(n2->cost() == Approx(32.0));
  CHECK(n3->cost() == Approx(36.0));
  CHECK(n3->depth() == 3);
  // Constraints accumulate per agent, oldest first.
  const auto c1 = n3->constraints(1);
  REQUIRE(c1.size() == 2);
  CHECK(c1[0].t_from == 1.0);
  CHECK(c1[1].t_from == 2.0);
  CHECK(n3->constraints(0).empty());
  CHECK(n3->constraints(2).size() == 1);
  CHECK(n1->constraints(1).size() == 1);
}

TEST_CASE("constraint tree: memory grows with replans, not nodes x agents", "[constraint_tree]") {
  std::vector<std::shared_ptr<const PlannedPath>> plans;
  for (int k = 0; k < 20; ++k) plans.push_back(straight({0, 10.0 * k}, {100, 10.0 * k}));
  const std::vector<long> before{plans[0].use_count(), plans[7].use_count()};
  const auto root = CtNode::root(0, plans, 1);
  const long with_root = plans[7].use_count();
  CHECK(with_root == before[1] + 1);
  // 1000 nodes, each replanning agent 3: the other agents' plans gain no owner.
  std::shared_ptr<const CtNode> n = root;
  for (int id = 1; id <= 1000; ++id)
    n = CtNode::child(n, id, on(3, 4, id), straight({0, 30}, {100 + id, 30}), 1);
  CHECK(plans[7].use_count() == with_root);
  CHECK(plans[0].use_count() == before[0] + 1);
  CHECK(n->plan(7).get() == plans[7].get());
  CHECK(n->constraints(3).size() == 1000);
}

TEST_CASE("constraint tree: a deep chain is released without recursion", "[constraint_tree]") {
  const auto root = CtNode::root(0, {straight({0, 0}, {1, 0}), straight({0, 3}, {1, 3})}, 1);
  std::weak_ptr<const CtNode> watch;
  {
    std::shared_ptr<const CtNode> n = root;
    const auto plan = straight({0, 3}, {2, 3});
    for (int id = 1; id <= 300000; ++id) n = CtNode::child(n, id, on(1, 0, 0.0), plan, 1);
    watch = n;
    CHECK(n->depth() == 300000);
  }  // the chain is freed here; a recursive release would overflow the stack
  CHECK(watch.expired());
  CHECK(root.use_count() == 1);
}

TEST_CASE("constraint tree: misuse is named", "[constraint_tree]") {
  const auto root = CtNode::root(0, {straight({0, 0}, {1, 0})}, 0);
  CHECK_THROWS_WITH(root->plan(1), "constraint tree node: agent 1 out of range [0, 1)");
  CHECK_THROWS_WITH(root->constraints(-1), "constraint tree node: agent -1 out of range [0, 1)");
  CHECK_THROWS_WITH(CtNode::child(root, 1, on(2, 0, 0.0), straight({0, 0}, {2, 0}), 0),
                    "constraint tree node: agent 2 out of range [0, 1)");
  CHECK_THROWS_WITH(CtNode::child(root, 1, on(0, 0, 0.0), nullptr, 0),
                    "constraint tree node: a child needs a plan");
  CHECK_THROWS_WITH(CtNode::child(nullptr, 1, on(0, 0, 0.0), straight({0, 0}, {2, 0}), 0),
                    "constraint tree node: a child needs a parent");
  CHECK_THROWS_WITH(CtNode::root(0, {nullptr}, 0), "constraint tree node: the root's agent 0 has no plan");
}
