#include "visemelab/analysis/plots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plot_canvas.hpp"

namespace vl {

using plot::Align;
using plot::Rgb;

namespace {

constexpr Rgb kInk{0.15, 0.15, 0.15};
constexpr Rgb kGrid{0.85, 0.85, 0.85};
constexpr double kPi = std::numbers::pi;

void line(cairo_t* cr, double x0, double y0, double x1, double y1, double width, Rgb c, double alpha = 1.0) {
  plot::set_colour(cr, c, alpha);
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

double max_text_width(cairo_t* cr, const std::vector<std::string>& labels, double size) {
  double w = 0;
  for (const auto& s : labels) w = std::max(w, plot::text_width(cr, s, size));
  return w;
}

/// A cairo context only for measuring text before the figure size is known.
struct Measurer {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 4, 4);
  cairo_t* cr = cairo_create(surface);
  ~Measurer() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
};

// ---------------------------------------------------------------- bubble plot
constexpr double kCell = 30;       // pt
constexpr double kLabelSize = 9;   // pt
constexpr Rgb kDiagonalShade{0.93, 0.93, 0.80};
constexpr Rgb kCorrect{0.0, 0.447, 0.698};
constexpr Rgb kConfusion{0.835, 0.369, 0.0};
constexpr Rgb kNone{0.55, 0.55, 0.55};

double bubble_radius(double p) { return 0.5 * kCell * 0.94 * std::sqrt(std::clamp(p, 0.0, 1.0)); }

}  // namespace

void write_bubble_plot(const std::filesystem::path& base, const std::vector<BubblePanel>& panels,
                       const std::vector<std::string>& class_labels) {
  if (panels.empty()) return;
  const std::size_t k = class_labels.size();
  std::vector<std::string> column_labels = class_labels;
  column_labels.push_back("none");
  Measurer m;
  const double row_label_w = max_text_width(m.cr, class_labels, kLabelSize) + 8;
  const double col_label_h = max_text_width(m.cr, column_labels, kLabelSize) + 8;
  const double grid_w = kCell * static_cast<double>(k + 1), grid_h = kCell * static_cast<double>(k);
  const double margin = 18, title_h = 22, axis_title = 16, legend_h = 54, gap = 36;
  const double panel_w = axis_title + row_label_w + grid_w;
  const double width = 2 * margin + static_cast<double>(panels.size()) * panel_w + static_cast<double>(panels.size() - 1) * gap;
  const double grid_top = margin + title_h + axis_title + col_label_h;
  const double height = grid_top + grid_h + legend_h + margin;

  plot::write_figure(base, {width, height}, [&](cairo_t* cr) {
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const ConfusionMatrix& mat = panels[p].matrix;
      const double x_panel = margin + static_cast<double>(p) * (panel_w + gap);
      const double gx = x_panel + axis_title + row_label_w, gy = grid_top;
      plot::set_colour(cr, kInk);
      plot::text(cr, gx + grid_w / 2, margin + 14, panels[p].title, 12, Align::Centre, false, 0, true);
      plot::text(cr, gx + grid_w / 2, margin + title_h + 10, "response", 10, Align::Centre);
      plot::text(cr, x_panel + 10, gy + grid_h / 2, "stimulus", 10, Align::Centre, false, -kPi / 2);
      // Diagonal cells shaded so the correct responses stand out at a glance.
      for (std::size_t i = 0; i < k; ++i) {
        plot::set_colour(cr, kDiagonalShade);
        cairo_rectangle(cr, gx + kCell * static_cast<double>(i), gy + kCell * static_cast<double>(i), kCell, kCell);
        cairo_fill(cr);
      }
      // Grid.
      for (std::size_t i = 0; i <= k; ++i)
        line(cr, gx, gy + kCell * static_cast<double>(i), gx + grid_w, gy + kCell * static_cast<double>(i), 0.5, kGrid);
      for (std::size_t j = 0; j <= k + 1; ++j)
        line(cr, gx + kCell * static_cast<double>(j), gy, gx + kCell * static_cast<double>(j), gy + grid_h,
             j == k ? 1.2 : 0.5, j == k ? kNone : kGrid);
      // Labels: rows right-aligned at the left, columns rotated above.
      for (std::size_t i = 0; i < k; ++i) {
        plot::set_colour(cr, kInk);
        plot::text(cr, gx - 5, gy + kCell * (static_cast<double>(i) + 0.5), class_labels[i], kLabelSize, Align::Right, true);
      }
      for (std::size_t j = 0; j <= k; ++j) {
        plot::set_colour(cr, j == k ? kNone : kInk);
        plot::text(cr, gx + kCell * (static_cast<double>(j) + 0.5) + 3, gy - 5, column_labels[j], kLabelSize, Align::Left,
                   false, -kPi / 2);
      }
      // Bubbles: area proportional to the row proportion.
      for (std::size_t i = 0; i < mat.rows() && i < k; ++i) {
        if (mat.row_total(i) <= 0) {
          plot::set_colour(cr, kNone);
          plot::text(cr, gx + grid_w + 4, gy + kCell * (static_cast<double>(i) + 0.5), "no trials", 7, Align::Left, true);
          continue;
        }
        for (std::size_t j = 0; j < mat.columns(); ++j) {
          const double prop = mat.proportion(i, j);
          if (prop <= 0) continue;
          const Rgb c = j == i ? kCorrect : (j == mat.none_column() ? kNone : kConfusion);
          cairo_new_path(cr);
          cairo_arc(cr, gx + kCell * (static_cast<double>(j) + 0.5), gy + kCell * (static_cast<double>(i) + 0.5),
                    bubble_radius(prop), 0, 2 * kPi);
          plot::set_colour(cr, c, 0.85);
          cairo_fill_preserve(cr);
          plot::set_colour(cr, c);
          cairo_set_line_width(cr, 0.6);
          cairo_stroke(cr);
        }
      }
    }
    // Legend: the area scale shared by all panels.
    const double ly = grid_top + grid_h + 30;
    double lx = margin + axis_title;
    plot::set_colour(cr, kInk);
    plot::text(cr, lx, ly, "circle area = proportion of responses:", 9, Align::Left, true);
    lx += plot::text_width(cr, "circle area = proportion of responses:", 9) + 16;
    for (double p : {0.05, 0.25, 0.5, 1.0}) {
      const double r = bubble_radius(p);
      cairo_new_path(cr);
      cairo_arc(cr, lx + r, ly - 3, r, 0, 2 * kPi);
      plot::set_colour(cr, kCorrect, 0.85);
      cairo_fill(cr);
      plot::set_colour(cr, kInk);
      plot::text(cr, lx + 2 * r + 4, ly, plot::fixed(p, 2), 9, Align::Left, true);
      lx += 2 * r + 40;
    }
    for (auto [name, colour] : {std::pair{"correct (diagonal)", kCorrect}, std::pair{"confusion", kConfusion},
                                std::pair{"none", kNone}}) {
      plot::set_colour(cr, colour);
      cairo_rectangle(cr, lx, ly - 8, 10, 10);
      cairo_fill(cr);
      plot::set_colour(cr, kInk);
      plot::text(cr, lx + 14, ly, name, 9, Align::Left, true);
      lx += plot::text_width(cr, name, 9) + 30;
    }
  });
}

// ---------------------------------------------------------------- axes shared by bars and lines
namespace {

struct Axes {
  double x, y, w, h;  // plot area
  double y_min, y_max;
  double to_y(double v) const { return y + h * (1 - (std::clamp(v, y_min, y_max) - y_min) / (y_max - y_min)); }
};

double nice_step(double range) {
  const double raw = range / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (f * mag >= raw) return f * mag;
  return 10 * mag;
}

void draw_y_axis(cairo_t* cr, const Axes& a, const std::string& label) {
  const double step = nice_step(a.y_max - a.y_min);
  int decimals = 0;  // enough to write every tick exactly (0.25 needs two)
  while (decimals < 4 && std::abs(std::round(step * std::pow(10, decimals)) - step * std::pow(10, decimals)) > 1e-9) ++decimals;
  for (double v = std::ceil(a.y_min / step - 1e-9) * step; v <= a.y_max + 1e-9; v += step) {
    const double y = a.to_y(v);
    line(cr, a.x, y, a.x + a.w, y, std::abs(v) < 1e-12 ? 1.0 : 0.5, std::abs(v) < 1e-12 ? kInk : kGrid);
    plot::set_colour(cr, kInk);
    plot::text(cr, a.x - 4, y, plot::fixed(std::abs(v) < 1e-12 ? 0.0 : v, decimals), 8, Align::Right, true);
  }
  line(cr, a.x, a.y, a.x, a.y + a.h, 1.0, kInk);
  plot::set_colour(cr, kInk);
  plot::text(cr, a.x - 38, a.y + a.h / 2, label, 9, Align::Centre, false, -kPi / 2);
}

void whisker(cairo_t* cr, const Axes& a, double x, double low, double high, double half_width) {
  if (std::isnan(low) || std::isnan(high)) return;
  const double y0 = a.to_y(low), y1 = a.to_y(high);
  line(cr, x, y0, x, y1, 1.0, kInk);
  line(cr, x - half_width, y0, x + half_width, y0, 1.0, kInk);
  line(cr, x - half_width, y1, x + half_width, y1, 1.0, kInk);
}

void legend(cairo_t* cr, double x, double y, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    plot::set_colour(cr, plot::series_colour(i));
    cairo_rectangle(cr, x, y - 8, 10, 10);
    cairo_fill(cr);
    plot::set_colour(cr, kInk);
    plot::text(cr, x + 14, y, names[i], 9);
    x += plot::text_width(cr, names[i], 9) + 30;
  }
}

/// What every chart panel opens with: its title, a legend of its series, its y axis.
template <class Series>
void panel_header(cairo_t* cr, const Axes& a, const std::string& title, const std::vector<Series>& series,
                  const std::string& y_label) {
  plot::set_colour(cr, kInk);
  plot::text(cr, a.x, 18, title, 12, Align::Left, false, 0, true);
  std::vector<std::string> names;
  for (const auto& s : series) names.push_back(s.name);
  legend(cr, a.x, 36, names);
  draw_y_axis(cr, a, y_label);
}

}  // namespace

void write_bar_chart(const std::filesystem::path& base, const BarChart& chart) {
  const std::size_t n_groups = chart.groups.size(), n_series = std::max<std::size_t>(chart.series.size(), 1);
  Measurer m;
  const double label_h = max_text_width(m.cr, chart.groups, 9) * std::sin(kPi / 5) + 16;
  const double group_w = std::max(40.0, 14.0 * static_cast<double>(n_series) + 16);
  Axes a{60, 48, group_w * static_cast<double>(n_groups), 220, chart.y_min, chart.y_max};
  const double width = std::max({a.x + a.w + 20, a.x + plot::text_width(m.cr, chart.title, 12, true) + 20, 360.0});
  const double height = a.y + a.h + label_h + 16;
  plot::write_figure(base, {width, height}, [&](cairo_t* cr) {
    panel_header(cr, a, chart.title, chart.series, chart.y_label);
    const double bar_w = (group_w - 16) / static_cast<double>(n_series);
    for (std::size_t g = 0; g < n_groups; ++g) {
      const double gx = a.x + group_w * static_cast<double>(g) + 8;
      for (std::size_t s = 0; s < chart.series.size(); ++s) {
        const BarSeries& series = chart.series[s];
        const double v = series.value.at(g);
        if (std::isnan(v)) continue;
        const double x = gx + bar_w * static_cast<double>(s);
        const double y0 = a.to_y(std::clamp(0.0, a.y_min, a.y_max)), y1 = a.to_y(v);
        plot::set_colour(cr, plot::series_colour(s));
        cairo_rectangle(cr, x + 1, std::min(y0, y1), bar_w - 2, std::abs(y1 - y0));
        cairo_fill(cr);
        whisker(cr, a, x + bar_w / 2, series.low.at(g), series.high.at(g), bar_w / 4);
      }
      plot::set_colour(cr, kInk);
      plot::text(cr, a.x + group_w * (static_cast<double>(g) + 0.5) + 4, a.y + a.h + 12, chart.groups[g], 9, Align::Right,
                 false, -kPi / 5);
    }
  });
}

void write_line_panels(const std::filesystem::path& base, const std::vector<std::string>& x_labels,
                       const std::vector<LinePanel>& panels) {
  const std::size_t n = x_labels.size();
  const double panel_w = std::max(200.0, 70.0 * static_cast<double>(n)), panel_h = 180, gap = 70;
  const double width = 60 + static_cast<double>(panels.size()) * (panel_w + gap);
  const double height = 50 + panel_h + 70;
  plot::write_figure(base, {width, height}, [&](cairo_t* cr) {
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const LinePanel& panel = panels[p];
      Axes a{60 + static_cast<double>(p) * (panel_w + gap), 50, panel_w, panel_h, panel.y_min, panel.y_max};
      panel_header(cr, a, panel.title, panel.series, panel.y_label);
      if (panel.guide) {
        cairo_save(cr);
        const double dash[] = {4, 3};
        cairo_set_dash(cr, dash, 2, 0);
        line(cr, a.x, a.to_y(*panel.guide), a.x + a.w, a.to_y(*panel.guide), 1.0, kInk, 0.6);
        cairo_restore(cr);
      }
      auto x_of = [&](std::size_t i) { return a.x + a.w * (static_cast<double>(i) + 0.5) / static_cast<double>(n); };
      for (std::size_t i = 0; i < n; ++i) {
        plot::set_colour(cr, kInk);
        plot::text(cr, x_of(i) + 4, a.y + a.h + 14, x_labels[i], 9, Align::Right, false, -kPi / 6);
      }
      for (std::size_t s = 0; s < panel.series.size(); ++s) {
        const LineSeries& series = panel.series[s];
        const double offset = (static_cast<double>(s) - 0.5 * static_cast<double>(panel.series.size() - 1)) * 6;
        plot::set_colour(cr, plot::series_colour(s));
        cairo_set_line_width(cr, 1.6);
        bool started = false;
        for (std::size_t i = 0; i < n; ++i) {
          if (std::isnan(series.y[i])) continue;
          if (started) cairo_line_to(cr, x_of(i) + offset, a.to_y(series.y[i]));
          else cairo_move_to(cr, x_of(i) + offset, a.to_y(series.y[i]));
          started = true;
        }
        cairo_stroke(cr);
        for (std::size_t i = 0; i < n; ++i) {
          if (std::isnan(series.y[i])) continue;
          whisker(cr, a, x_of(i) + offset, series.low[i], series.high[i], 3);
          plot::set_colour(cr, plot::series_colour(s));
          cairo_new_path(cr);
          cairo_arc(cr, x_of(i) + offset, a.to_y(series.y[i]), 3.5, 0, 2 * kPi);
          cairo_fill(cr);
          plot::set_colour(cr, kInk);
          // Even series label above the point, odd below, so two close series stay readable.
          plot::text(cr, x_of(i) + offset + 6, a.to_y(series.y[i]) + (s % 2 == 0 ? -4 : 11), plot::fixed(series.y[i], 3), 7.5);
        }
      }
    }
  });
}

}  // namespace vl
