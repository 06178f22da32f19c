// vl::tutor::write_pictures (pictures.hpp).
#include "visemelab/tutor/pictures.hpp"

#include <algorithm>
#include <string>

#include "caption.hpp"

namespace vl::tutor {

std::vector<std::filesystem::path> write_pictures(Scene& scene, const InternalVisemes& visemes,
                                                  const std::vector<Phoneme>& phonemes, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;
  auto write = [&](const std::string& name, const render::Image& img) {
    written.push_back(dir / (name + ".png"));
    render::write_png(written.back(), img, 6);
  };
  const ParameterSet& set = scene.parameter_set();
  for (const Phoneme p : phonemes) {
    const InternalViseme* viseme = visemes.of(p);
    const bool lips = viseme ? viseme->lips : true;
    const std::string ph(arpabet(p));
    const std::vector<double> values = set.targets(p);
    std::vector<ViewChoice> all;
    for (const TutorView v : {TutorView::Front, TutorView::Side, TutorView::SideCut, TutorView::Top}) {
      all.push_back({v, lips});
      write(ph + "-" + view_name(v), scene.draw(values, all.back()));
    }
    write(ph + "-views", scene.draw_tiled(values, all, 2));
    if (!viseme || viseme->phases.empty()) continue;
    // A row per phase, in the viseme's views: tiles of one picture per phase, stacked.
    const std::vector<ViewChoice> views = views_for(viseme);
    std::vector<render::Image> rows;
    for (const VisemePhase& phase : viseme->phases) {
      const std::vector<double> at = set.targets(phase.phoneme);
      for (const ViewChoice& v : views) write(ph + "-" + phase.name + "-" + view_name(v.view), scene.draw(at, v));
      rows.push_back(scene.draw_side_by_side(at, views));
      const double size_px = std::max(12.0, rows.back().height_px / 20.0);
      draw_label(rows.back(), phase.name + ": /" + std::string(arpabet(phase.phoneme)) + "/", 6,
                 rows.back().height_px - static_cast<int>(2.2 * size_px), size_px);
    }
    render::Image stacked(rows.front().width_px, 0);
    for (const render::Image& row : rows) {
      stacked.rgb.insert(stacked.rgb.end(), row.rgb.begin(), row.rgb.end());
      stacked.height_px += row.height_px;
    }
    write(ph + "-phases", stacked);
  }
  return written;
}

}  // namespace vl::tutor
