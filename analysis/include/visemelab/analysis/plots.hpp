// The analysis figures, drawn with cairo and written as <base>.png, <base>.svg and <base>.pdf.
//
// - Bubble plot (seed Figure 2): one panel per talker, stimulus classes as rows, response
//   classes (plus `none`) as columns; each circle's AREA is proportional to the row proportion
//   (radius = r_max * sqrt(p), r_max fills the cell at p = 1), the same scale in every panel;
//   the diagonal cells are shaded and their circles drawn in a second colour.
// - Grouped bar chart (per-viseme accuracy, per-viseme change) with interval whiskers.
// - Line panels across experiments (compare): one panel per statistic, whiskers for intervals.
//
//   vl::write_bubble_plot("REPORT/bubbles", {{"natural", m1}, {"synthetic", m2}}, labels);
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/analysis/confusion_matrix.hpp"

namespace vl {

struct BubblePanel {
  std::string title;      ///< e.g. "natural: .689 correct (n = 3168)"
  ConfusionMatrix matrix;
};

/// `class_labels`: how each class is labelled (its phonemes, "p b m"), one per matrix row.
void write_bubble_plot(const std::filesystem::path& base, const std::vector<BubblePanel>& panels,
                       const std::vector<std::string>& class_labels);

struct BarSeries {
  std::string name;
  std::vector<double> value, low, high;  ///< one per group; NaN low/high: no whisker
};

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> groups;
  std::vector<BarSeries> series;
  double y_min = 0, y_max = 1;
};

void write_bar_chart(const std::filesystem::path& base, const BarChart& chart);

struct LineSeries {
  std::string name;
  std::vector<double> y, low, high;  ///< one per x position
};

struct LinePanel {
  std::string title, y_label;
  std::vector<LineSeries> series;
  double y_min = 0, y_max = 1;
  std::optional<double> guide;  ///< a dashed horizontal line (e.g. difference 0, ratio 1)
};

void write_line_panels(const std::filesystem::path& base, const std::vector<std::string>& x_labels,
                       const std::vector<LinePanel>& panels);

}  // namespace vl
