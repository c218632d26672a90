// The SVG marks of bodies, shared by the picture (svg_render) and the
// animation (html_render).

#include <string>
#include <vector>

#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

std::string svg_circle(const char* cls, const Vec2& c_px, double r_px, const std::string& style) {
  return "<circle class=\"" + std::string(cls) + "\" cx=\"" + format_fixed(c_px.x(), 2) + "\" cy=\"" +
         format_fixed(c_px.y(), 2) + "\" r=\"" + format_fixed(r_px, 2) + "\" " + style + "/>\n";
}

std::string svg_body(const char* cls, const Body& body, const Vec2& p, double theta, const PixelFrame& f,
                     const std::string& style) {
  if (body.is_disk()) return svg_circle(cls, f.to_px(p), body.radius() * f.scale, style);
  std::string out = "<polygon class=\"" + std::string(cls) + "\" points=\"";
  const std::vector<Vec2> outline = body.outline(p, theta);
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2 q = f.to_px(outline[k]);
    if (k > 0) out += ' ';
    out += format_fixed(q.x(), 2) + "," + format_fixed(q.y(), 2);
  }
  return out + "\" " + style + "/>\n";
}

std::string svg_poses(const Body& body, const Trajectory& trajectory, const PixelFrame& f,
                      const std::string& colour, const std::string& extra) {
  const double t0 = trajectory.start_time();
  const double span = trajectory.end_time() - t0;
  if (!(span > 0.0)) return {};
  const std::string style =
      "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1\" stroke-opacity=\"0.6\"" + extra;
  std::string out;
  for (int k = 1; k <= kDrawnPoses; ++k) {
    const double t = t0 + span * k / (kDrawnPoses + 1);
    out += svg_body("pose", body, trajectory.position_at(t), trajectory.heading_at(t), f, style);
  }
  return out;
}

double drawn_heading(const Agent& agent, const AgentPlan* plan, bool at_goal) {
  if (plan && !plan->trajectory.empty())
    return at_goal ? plan->trajectory.back().theta : plan->trajectory.front().theta;
  return agent.heading == HeadingMode::Fixed ? agent.theta : 0.0;
}

}  // namespace cecbs::tools
