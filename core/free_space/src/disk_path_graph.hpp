#pragma once
// Private to disk_shortest_path.cpp: the tangent graph over the kept corner
// circles of one (map, radius) (disk_shortest_path.hpp states the method and
// the tolerances). Built once by the constructor, read-only afterwards.

#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "disk_free_space.hpp"

namespace cecbs::disk_path {

// A corner circle kept in the graph: centre, quarter (disk_free_space.hpp; -1
// for a polygon vertex), free pieces, radius (r about a box corner or a polygon
// vertex, R + r for a quarter of a circle obstacle of radius R), and its arc of
// free directions (CornerArc: local angles from phi0, span, end directions).
struct Corner {
  Vec2 c;
  int quadrant;
  std::vector<Interval> free;
  double rho;
  double phi0;
  double span;
  Vec2 first;
  Vec2 last;
};

// A tangent point on a corner circle, wrapped counter-clockwise (dir +1) or
// clockwise (-1); corner -1 for the start and the goal.
struct Node {
  Vec2 p;
  int corner;
  int dir;
  double angle;  // local angle on the corner's arc
  int piece;     // index into Corner::free
};

struct Edge {
  int to;
  double w;
};

// A tangent point on a circle with the wrapping direction a path takes there.
struct Touch {
  Vec2 p;
  int dir;
};

// Moving along d at p with the centre c on the left is counter-clockwise.
int wrap_dir(const Vec2& d, const Vec2& c, const Vec2& p);
// Is unit direction u in the corner's closed arc of directions (up to rounding)?
bool in_arc(const Corner& k, const Vec2& u);
// Angle of p about k.c from the arc's first direction, in (-pi, pi].
double local_angle(const Corner& k, const Vec2& p);
// The free piece holding angle a (then clamped into it), or -1.
int find_piece(const Corner& k, double& a);
// Where paths leaving p touch circle (c, r) (for paths reaching p, reverse the
// directions). A point on the circle, which the slack lets count as free,
// touches it where it is, in both directions.
std::vector<Touch> point_tangents(const Vec2& p, const Vec2& c, double r);

class Graph {
 public:
  // The graph of `map`. Throws std::invalid_argument for a radius or map that
  // cannot be used (DiskShortestPaths' constructor states the conditions).
  Graph(const Map& map, double radius);
  Graph(const Graph&) = delete;  // fs points into map
  Graph& operator=(const Graph&) = delete;

  // The first rail node met travelling from angle a in direction dir (forward),
  // or the last one before it (!forward); -1 if none.
  int rail_neighbour(int k, int dir, double a, bool forward) const;

  Map map;
  double r;
  FreeSpace fs;
  std::vector<Corner> corners;
  std::vector<Node> nodes;
  std::vector<int> adj_start;  // CSR: out-edges of node v are adj[adj_start[v] .. adj_start[v + 1])
  std::vector<Edge> adj;
  std::vector<int> rail_start;  // rail of (corner k, dir): rail[rail_start[2k + (dir > 0)] ..], by angle
  std::vector<int> rail;

 private:
  using EdgeList = std::vector<std::pair<int, Edge>>;
  void build_corners();
  void build_segments(EdgeList& edges);
  void add_bitangent(int ka, const Vec2& ua, int kb, const Vec2& ub, Scratch& scratch, EdgeList& edges);
  void add_junction(int ka, int kb, EdgeList& edges);
  void build_rails(EdgeList& edges);
  void build_csr(const EdgeList& edges);
};

}  // namespace cecbs::disk_path
