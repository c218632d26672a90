#include "video_frames.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "picture_marks.hpp"

namespace cecbs::tools {

namespace {

constexpr double kMargin = 16.0;     // around the map [px]
constexpr double kTopBand = 30.0;    // the title and time line [px]
constexpr double kLegendRow = 22.0;  // a row of the legend under the map [px]
constexpr double kLegendFont = 12.0;
constexpr double kNameFont = 12.0;

struct Rgb {
  double r, g, b;
};

Rgb rgb(const std::string& hex) {
  auto channel = [&](std::size_t at) { return std::stoi(hex.substr(at, 2), nullptr, 16) / 255.0; };
  return {channel(1), channel(3), channel(5)};
}

int even_ceil(double v) {
  const int n = static_cast<int>(std::ceil(v));
  return n + (n % 2);
}

// A legend item: its mark, drawn in a 16 px wide slot left of the text.
enum class Mark { Start, Goal, Waiting };

struct LegendEntry {
  Mark mark;
  const char* text;
};

}  // namespace

struct VideoFrames::Impl {
  const Scenario& scenario;
  const Solution& solution;
  const RenderOptions options;
  AtGoal at_goal;
  std::string title;
  PixelFrame f;
  double end = 0.0;
  std::vector<LegendEntry> legend;
  std::vector<std::pair<int, double>> legend_at;  // per entry: its row and x [px]
  int legend_rows = 0;
  std::vector<std::vector<Wait>> waits;  // per scenario agent
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;

  Impl(const Scenario& sc, const Solution& sol, const RenderOptions& opt)
      : scenario(sc), solution(sol), options(opt), at_goal(resolve_at_goal(sol, opt)) {
    const PixelFrame svg = pixel_frame(sc, opt);  // validates the options and bounds
    f.bounds = svg.bounds;
    f.scale = svg.scale;
    f.origin = Vec2(kMargin, kTopBand);
    f.width = even_ceil(f.bounds.width() * f.scale + 2.0 * kMargin);
    if (!opt.title)
      title = sc.source.empty() ? "scenario" : sc.source.substr(sc.source.find_last_of('/') + 1);
    else
      title = *opt.title;
    end = plan_end_time(sol);
    for (const Agent& agent : sc.agents) {
      const int idx = sol.find_agent(agent.name);
      waits.push_back(idx < 0 ? std::vector<Wait>{}
                              : waits_of(sol.agents[static_cast<std::size_t>(idx)].trajectory));
    }
    // A scratch surface measures the legend's text before the frame's size is known.
    cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cr = cairo_create(scratch);
    layout_legend();
    cairo_destroy(cr);
    cairo_surface_destroy(scratch);
    const double bottom = legend_rows > 0 ? 6.0 + legend_rows * kLegendRow : kMargin;
    f.legend_top = kTopBand + f.bounds.height() * f.scale + 6.0;
    f.height = even_ceil(kTopBand + f.bounds.height() * f.scale + bottom);
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(f.width),
                                         static_cast<int>(f.height));
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(surface);
      throw std::runtime_error("video: cannot make a " + std::to_string(static_cast<int>(f.width)) + " x " +
                               std::to_string(static_cast<int>(f.height)) + " image");
    }
    cr = cairo_create(surface);
    if (cairo_image_surface_get_stride(surface) != 4 * static_cast<int>(f.width)) {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
      throw std::runtime_error(
          "video: cairo pads the image rows, which the frames sent to ffmpeg cannot carry");
    }
  }
  ~Impl() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }

  bool any_wait() const {
    return std::any_of(waits.begin(), waits.end(), [](const std::vector<Wait>& w) { return !w.empty(); });
  }

  double text_width(const std::string& text, double size, bool bold) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, text.c_str(), &ext);
    return ext.x_advance;
  }

  double scale_bar_px() const { return options.show_scale_bar ? scale_bar_length(f) * f.scale : 0.0; }

  // The entries left to right, wrapping; the first row leaves room for the scale bar.
  void layout_legend() {
    if (options.show_legend) {
      if (options.show_markers) {
        legend.push_back({Mark::Start, "start"});
        legend.push_back({Mark::Goal, "goal"});
      }
      if (options.show_waits && any_wait()) legend.push_back({Mark::Waiting, "standing still"});
    }
    double x = kMargin;
    int row = 0;
    for (const LegendEntry& e : legend) {
      const double w = 20.0 + text_width(e.text, kLegendFont, false) + 14.0;
      const double room =
          f.width - kMargin - (row == 0 && scale_bar_px() > 0.0 ? scale_bar_px() + 20.0 : 0.0);
      if (x > kMargin && x + w - 14.0 > room) {
        ++row;
        x = kMargin;
      }
      legend_at.emplace_back(row, x);
      x += w;
    }
    legend_rows = legend.empty() ? (options.show_scale_bar ? 1 : 0) : legend_at.back().first + 1;
  }

  void set_colour(const Rgb& c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

  void rect(const Rect& r) {
    const Vec2 tl = f.to_px({r.min.x(), r.max.y()});
    cairo_rectangle(cr, tl.x(), tl.y(), r.width() * f.scale, r.height() * f.scale);
  }

  // The obstacle's outline added to the current path, as a closed sub-path.
  void obstacle_path(const Obstacle& o) {
    switch (o.kind()) {
      case Obstacle::Kind::Box:
        rect(o.box());
        return;
      case Obstacle::Kind::Circle: {
        const Vec2 c = f.to_px(o.center());
        cairo_new_sub_path(cr);
        cairo_arc(cr, c.x(), c.y(), o.radius() * f.scale, 0.0, 2.0 * M_PI);
        cairo_close_path(cr);
        return;
      }
      case Obstacle::Kind::Polygon:
        cairo_new_sub_path(cr);
        for (const Vec2& v : o.vertices()) {
          const Vec2 q = f.to_px(v);
          cairo_line_to(cr, q.x(), q.y());
        }
        cairo_close_path(cr);
        return;
    }
  }

  // The body's outline at pose (p, theta) as the current path.
  void body_path(const Body& body, const Vec2& p, double theta) {
    cairo_new_path(cr);
    if (body.is_disk()) {
      const Vec2 c = f.to_px(p);
      cairo_arc(cr, c.x(), c.y(), std::max(body.radius() * f.scale, 1.5), 0.0, 2.0 * M_PI);
      return;
    }
    for (const Vec2& v : body.outline(p, theta)) {
      const Vec2 q = f.to_px(v);
      cairo_line_to(cr, q.x(), q.y());
    }
    cairo_close_path(cr);
  }

  void draw_map() {
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_paint(cr);
    rect(f.bounds);
    set_colour(rgb("#fbfbf8"), 1.0);
    cairo_fill_preserve(cr);
    set_colour(rgb(kInkColour), 1.0);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    for (const Obstacle& o : scenario.map.obstacles) obstacle_path(o);
    set_colour(rgb("#6e6e6e"), 1.0);
    cairo_fill(cr);
  }

  void set_dash(const std::string& dash) {
    std::vector<double> lengths;
    std::size_t at = 0;
    while (at < dash.size()) {
      std::size_t used = 0;
      lengths.push_back(std::stod(dash.substr(at), &used));
      at += used;
    }
    cairo_set_dash(cr, lengths.data(), static_cast<int>(lengths.size()), 0.0);
  }

  // The start marker (a filled square) and the goal marker (a cross), as in the picture.
  void start_marker(const Vec2& c, double r_px, const Rgb& colour) {
    const double side = start_marker_side(r_px);
    cairo_rectangle(cr, c.x() - side / 2.0, c.y() - side / 2.0, side, side);
    set_colour(colour, 1.0);
    cairo_fill_preserve(cr);
    set_colour(rgb(kInkColour), 1.0);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }

  void goal_marker(const Vec2& c, double r_px, const Rgb& colour) {
    const double h = goal_marker_half(r_px);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const auto& [paint, width] : {std::pair{Rgb{1.0, 1.0, 1.0}, 5.0}, std::pair{colour, 2.5}}) {
      cairo_new_path(cr);
      cairo_move_to(cr, c.x() - h, c.y() - h);
      cairo_line_to(cr, c.x() + h, c.y() + h);
      cairo_move_to(cr, c.x() - h, c.y() + h);
      cairo_line_to(cr, c.x() + h, c.y() - h);
      set_colour(paint, 1.0);
      cairo_set_line_width(cr, width);
      cairo_stroke(cr);
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  }

  void draw_agent_marks(std::size_t k, const Agent& agent, const Trajectory& tr) {
    const Rgb c = rgb(agent_colour(k));
    cairo_new_path(cr);
    const Trajectory drawn = drawn_path(tr);
    for (const TimedPoint& q : drawn.points()) {
      const Vec2 p = f.to_px(q.p);
      cairo_line_to(cr, p.x(), p.y());
    }
    set_colour(c, 0.7);
    cairo_set_line_width(cr, 1.5);
    set_dash(agent_dash(k));
    cairo_stroke(cr);
    body_path(agent.body, tr.back().p, tr.back().theta);
    const double goal_dash[] = {4.0, 3.0};
    cairo_set_dash(cr, goal_dash, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }

  void draw_markers(const std::vector<std::pair<std::size_t, const Trajectory*>>& planned) {
    for (const auto& [k, tr] : planned) {
      const Agent& agent = scenario.agents[k];
      start_marker(f.to_px(agent.start), agent.radius() * f.scale, rgb(agent_colour(k)));
    }
    for (const auto& [k, tr] : planned) {  // goals over starts, as in the picture
      const Agent& agent = scenario.agents[k];
      goal_marker(f.to_px(agent.goal), agent.radius() * f.scale, rgb(agent_colour(k)));
    }
  }

  bool shown(const Trajectory& tr, double t) const { return at_goal != AtGoal::Vanish || t <= tr.end_time(); }

  void draw_body(std::size_t k, const Agent& agent, const Trajectory& tr, double t) {
    if (!shown(tr, t)) return;
    body_path(agent.body, tr.position_at(t), tr.heading_at(t));
    set_colour(rgb(agent_colour(k)), 0.85);
    cairo_fill_preserve(cr);
    set_colour(rgb("#111111"), 1.0);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }

  // A dashed ring round a body that stands still at t.
  void waiting_ring(const Vec2& c, double r_px) {
    cairo_new_path(cr);
    cairo_arc(cr, c.x(), c.y(), std::max(r_px, 1.5) + 4.0, 0.0, 2.0 * M_PI);
    const double dash[] = {3.0, 2.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    set_colour(rgb("#111111"), 1.0);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }

  // Text with a white halo, as the picture's labels.
  void halo_text(const Vec2& at, const std::string& text, double size, bool bold, const Rgb& colour) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_new_path(cr);
    cairo_move_to(cr, at.x(), at.y());
    cairo_text_path(cr, text.c_str());
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(cr, 3.0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
    set_colour(colour, 1.0);
    cairo_fill(cr);
  }

  // The name up and to the right of the body, or to its left where it would leave the frame.
  void draw_name(std::size_t k, const Agent& agent, const Trajectory& tr, double t) {
    if (!shown(tr, t)) return;
    const Vec2 c = f.to_px(tr.position_at(t));
    const double r_px = std::max(agent.radius() * f.scale, 1.5);
    const double w = text_width(agent.name, kNameFont, true);
    Vec2 at = c + Vec2(r_px + 3.0, -r_px - 3.0);
    if (at.x() + w > f.width - 2.0) at.x() = c.x() - r_px - 3.0 - w;
    at.y() = std::max(at.y(), kNameFont + 2.0);
    halo_text(at, agent.name, kNameFont, true, rgb(agent_colour(k)));
  }

  void draw_caption(double t) {
    const std::string line = (title.empty() ? std::string() : title + "   ") + "t = " + format_fixed(t, 2) +
                             " / " + format_fixed(end, 2);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 14.0);
    set_colour(rgb("#111111"), 1.0);
    cairo_move_to(cr, kMargin, kTopBand - 10.0);
    cairo_show_text(cr, line.c_str());
  }

  void draw_legend_mark(Mark mark, double x, double y) {
    const Rgb ink = rgb("#555555");
    if (mark == Mark::Start) return start_marker({x + 7.0, y}, 8.0, ink);
    if (mark == Mark::Goal) return goal_marker({x + 7.0, y}, 12.0, ink);
    cairo_new_path(cr);
    cairo_arc(cr, x + 7.0, y, 4.0, 0.0, 2.0 * M_PI);
    set_colour(ink, 0.85);
    cairo_fill(cr);
    waiting_ring({x + 7.0, y}, 4.0);
  }

  void draw_legend() {
    const double y0 = f.legend_top + 0.5 * kLegendRow;
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (std::size_t i = 0; i < legend.size(); ++i) {
      const double y = y0 + legend_at[i].first * kLegendRow, x = legend_at[i].second;
      draw_legend_mark(legend[i].mark, x, y);
      cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
      cairo_set_font_size(cr, kLegendFont);
      set_colour(rgb(kInkColour), 1.0);
      cairo_move_to(cr, x + 20.0, y + 4.0);
      cairo_show_text(cr, legend[i].text);
    }
    if (!options.show_scale_bar) return;
    // The bar as in the picture: a round length, ticks up at both ends, its length above.
    const double len = scale_bar_length(f), right = f.width - kMargin, y = y0 + 6.0;
    const double left = right - len * f.scale;
    cairo_new_path(cr);
    cairo_move_to(cr, left, y - 4.0);
    cairo_line_to(cr, left, y);
    cairo_line_to(cr, right, y);
    cairo_line_to(cr, right, y - 4.0);
    set_colour(rgb(kInkColour), 1.0);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    const std::string label = scale_bar_label(len);
    cairo_set_font_size(cr, 11.0);
    cairo_move_to(cr, 0.5 * (left + right) - 0.5 * text_width(label, 11.0, false), y - 7.0);
    set_colour(rgb(kInkColour), 1.0);
    cairo_show_text(cr, label.c_str());
  }

  const unsigned char* draw(double t) {
    draw_map();
    std::vector<std::pair<std::size_t, const Trajectory*>> planned;
    for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
      const int idx = solution.find_agent(scenario.agents[k].name);
      if (idx < 0 || solution.agents[static_cast<std::size_t>(idx)].trajectory.empty()) continue;
      planned.emplace_back(k, &solution.agents[static_cast<std::size_t>(idx)].trajectory);
    }
    for (const auto& [k, tr] : planned) draw_agent_marks(k, scenario.agents[k], *tr);
    if (options.show_markers) draw_markers(planned);
    for (const auto& [k, tr] : planned) draw_body(k, scenario.agents[k], *tr, t);
    if (options.show_waits)
      for (const auto& [k, tr] : planned)
        if (shown(*tr, t) && waiting_at(waits[k], t))
          waiting_ring(f.to_px(tr->position_at(t)), scenario.agents[k].radius() * f.scale);
    if (options.show_names)
      for (const auto& [k, tr] : planned) draw_name(k, scenario.agents[k], *tr, t);
    draw_caption(t);
    if (legend_rows > 0) draw_legend();
    cairo_surface_flush(surface);
    return cairo_image_surface_get_data(surface);
  }
};

VideoFrames::VideoFrames(const Scenario& scenario, const Solution& solution, const RenderOptions& render)
    : impl_(std::make_unique<Impl>(scenario, solution, render)) {}

VideoFrames::~VideoFrames() = default;

int VideoFrames::width() const {
  return static_cast<int>(impl_->f.width);
}

int VideoFrames::height() const {
  return static_cast<int>(impl_->f.height);
}

const unsigned char* VideoFrames::draw(double t) {
  return impl_->draw(t);
}

const PixelFrame& VideoFrames::frame() const {
  return impl_->f;
}

}  // namespace cecbs::tools
