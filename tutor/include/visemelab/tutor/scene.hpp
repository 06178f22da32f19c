// The speech tutor's pictures (seed section 9, Table 2): the head at any parameter values, or at a
// phoneme's targets, in the four views inside the mouth (render/inside_view.hpp: front and side
// half transparent, the side cut, the top view with the EPG electrodes), one view or several side
// by side, each labelled. The window, the lesson clips and `tutor --pictures` all draw with it.
//
// A GL context must be current on the calling thread (an OffscreenContext, or the tutor's
// window), and stay current while the scene is used.
//
//   vl::render::OffscreenContext gl;
//   vl::tutor::Scene scene(vl::ParameterSet::load(path), {});
//   vl::render::Image cut = scene.draw(set.targets(vl::Phoneme::S), {vl::tutor::TutorView::SideCut, false});
//   vl::render::Image both = scene.draw_side_by_side(values, {{TutorView::SideCut, true}, {TutorView::Top, true}});
#pragma once
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "visemelab/render/draw_style.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/tutor/internal_visemes.hpp"

namespace vl::head {
class Head;
struct HeadShape;
}

namespace vl::tutor {

/// A view as the tutor shows it: which, and whether the lips are drawn.
struct ViewChoice {
  TutorView view = TutorView::SideCut;
  bool lips = true;
};

struct SceneOptions {
  int view_width_px = 480;   ///< each view's picture
  int view_height_px = 360;
  int msaa_samples = 4;
  std::string epg_layout = "reading62";  ///< the electrodes the top view shows
  bool labels = true;                    ///< each view's name in its top-left corner
  /// A reshaped talker's head (`visemelab reshape`, HeadOptions::shape); null: the canonical one.
  std::shared_ptr<const head::HeadShape> head_shape;
  /// Throws vl::OptionError naming the field: sides even, 64..2048; samples 1..16.
  void validate() const;
};

class Scene {
 public:
  /// Builds the head for `set` and places the layout's electrodes (InputError for a set the
  /// head does not know or a missing layout).
  Scene(const ParameterSet& set, const SceneOptions& options);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const ParameterSet& parameter_set() const;
  const head::Head& head() const;
  const SceneOptions& options() const;

  /// `values`: one per set parameter, set order.
  render::Image draw(std::span<const double> values, const ViewChoice& view);
  /// The views left to right, 8 px apart, on a dark grey.
  render::Image draw_side_by_side(std::span<const double> values, const std::vector<ViewChoice>& views);
  /// Where each electrode of the layout sits on the palatogram grid, (row, column) from 1, in
  /// layout order; and which of them the tongue touches at `values` (synthetic EPG's test: the
  /// tongue's surface within 0.5 mm), for the tutor's EPG panel.
  std::vector<std::pair<int, int>> electrode_grid() const;
  std::vector<bool> contacts(std::span<const double> values);
  /// The views in rows of `columns`, left to right and top to bottom, 8 px apart. `overlay`: dots
  /// drawn over every view at head positions (the workbench's measured tongue points).
  render::Image draw_tiled(std::span<const double> values, const std::vector<ViewChoice>& views, int columns,
                           const std::vector<render::PointMark>& overlay = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The views a viseme's entry names (the preferred first), with its lips; for a phoneme without
/// an internal viseme (vowels, /p b m f v hh/): the side cut and the front view, with the lips.
std::vector<ViewChoice> views_for(const InternalViseme* viseme);

}  // namespace vl::tutor
