// vl::tutor::Scene (scene.hpp): one head, one renderer and one frame target, and an
// InsideDrawing per (view, lips) made when first asked for.
#include "visemelab/tutor/scene.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "caption.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/epg/layout.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/proximity.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/render/inside_view.hpp"

namespace vl::tutor {

namespace {
constexpr int kGap_px = 8;
head::HeadOptions head_options(const SceneOptions& o) {
  head::HeadOptions h;
  h.shape = o.head_shape;
  return h;
}
}  // namespace

void SceneOptions::validate() const {
  const auto side_ok = [](int px) { return px >= 64 && px <= 2048 && px % 2 == 0; };
  if (!side_ok(view_width_px)) throw OptionError("view_width_px", "must be even and 64..2048, got " + std::to_string(view_width_px));
  if (!side_ok(view_height_px)) throw OptionError("view_height_px", "must be even and 64..2048, got " + std::to_string(view_height_px));
  if (msaa_samples < 1 || msaa_samples > 16) throw OptionError("msaa_samples", "must be 1..16, got " + std::to_string(msaa_samples));
}

struct Scene::Impl {
  SceneOptions options;
  ParameterSet set;
  head::Head head;
  head::HeadMesh mesh;
  render::HeadRenderer renderer;
  render::FrameTarget target;
  epg::ElectrodeLayout layout;
  std::vector<glm::vec3> electrodes_mm;
  std::map<std::pair<int, bool>, render::InsideDrawing> drawings;

  Impl(const ParameterSet& s, const SceneOptions& o)
      : options((o.validate(), o)),
        set(s),
        head(set, head_options(o)),
        mesh(head.neutral()),
        renderer(mesh),
        target(o.view_width_px, o.view_height_px, o.msaa_samples),
        layout(epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path(o.epg_layout))),
        electrodes_mm(epg::electrode_positions_mm(head, layout)) {
    renderer.set_mouth_centre(head.mouth_centre_mm());
  }

  render::InsideDrawing& drawing(const ViewChoice& v) {
    const std::pair<int, bool> key{static_cast<int>(v.view), v.lips};
    auto it = drawings.find(key);
    if (it == drawings.end())
      it = drawings.emplace(key, render::InsideDrawing(head, render::InsideViewOptions{v.view, v.lips}, electrodes_mm)).first;
    return it->second;
  }

  void pose(std::span<const double> values) {
    if (values.size() != set.parameter_count())
      throw std::invalid_argument("tutor::Scene: " + std::to_string(values.size()) + " values for " +
                                  std::to_string(set.parameter_count()) + " parameters");
    head.deform(values, mesh);
    renderer.update(mesh);
  }

  render::Image draw_posed(const ViewChoice& v, const std::vector<render::PointMark>& overlay = {}) {
    render::InsideDrawing& d = drawing(v);
    target.bind();
    const render::DrawStyle& style = d.prepare(renderer, mesh);
    const render::Camera camera = d.camera(double(target.width_px()) / target.height_px());
    if (overlay.empty()) {
      renderer.draw(camera, target.width_px(), target.height_px(), style);
    } else {
      render::DrawStyle with = style;
      with.marks.insert(with.marks.end(), overlay.begin(), overlay.end());
      renderer.draw(camera, target.width_px(), target.height_px(), with);
    }
    render::Image img = target.read();
    if (options.labels) {
      const std::string label = view_name(v.view) + (v.lips ? "" : ", no lips");
      draw_label(img, label, 6, 6, std::max(12.0, img.height_px / 24.0));
    }
    return img;
  }
};

Scene::Scene(const ParameterSet& set, const SceneOptions& options) : impl_(std::make_unique<Impl>(set, options)) {}
Scene::~Scene() = default;

const ParameterSet& Scene::parameter_set() const { return impl_->set; }
const head::Head& Scene::head() const { return impl_->head; }
const SceneOptions& Scene::options() const { return impl_->options; }

render::Image Scene::draw(std::span<const double> values, const ViewChoice& view) {
  impl_->pose(values);
  return impl_->draw_posed(view);
}

std::vector<std::pair<int, int>> Scene::electrode_grid() const {
  std::vector<std::pair<int, int>> out;
  for (const epg::Electrode& e : impl_->layout.electrodes) out.emplace_back(e.id.row, e.id.column);
  return out;
}

std::vector<bool> Scene::contacts(std::span<const double> values) {
  impl_->pose(values);
  const head::ProximitySensors sensors(impl_->electrodes_mm, head::ProximityOptions{});
  std::vector<bool> touched;
  sensors.sense(impl_->mesh.positions_mm, impl_->head.tongue_triangle_indices(), touched);
  return touched;
}

render::Image Scene::draw_side_by_side(std::span<const double> values, const std::vector<ViewChoice>& views) {
  return draw_tiled(values, views, std::max<int>(1, static_cast<int>(views.size())));
}

render::Image Scene::draw_tiled(std::span<const double> values, const std::vector<ViewChoice>& views, int columns,
                               const std::vector<render::PointMark>& overlay) {
  if (columns < 1) throw std::invalid_argument("tutor::Scene::draw_tiled: columns must be at least 1");
  impl_->pose(values);
  const int w = impl_->options.view_width_px, h = impl_->options.view_height_px;
  const int n = static_cast<int>(views.size()), cols = std::min(columns, std::max(n, 1));
  const int rows = std::max(1, (n + cols - 1) / cols);
  render::Image out(cols * w + (cols - 1) * kGap_px, rows * h + (rows - 1) * kGap_px);
  std::fill(out.rgb.begin(), out.rgb.end(), std::uint8_t{40});
  for (int k = 0; k < n; ++k) {
    const render::Image one = impl_->draw_posed(views[static_cast<std::size_t>(k)], overlay);
    const int x0 = (k % cols) * (w + kGap_px), y0 = (k / cols) * (h + kGap_px);
    for (int y = 0; y < h; ++y) std::copy_n(one.pixel(0, y), 3 * w, out.pixel(x0, y0 + y));
  }
  return out;
}

std::vector<ViewChoice> views_for(const InternalViseme* viseme) {
  if (!viseme) return {{TutorView::SideCut, true}, {TutorView::Front, true}};
  std::vector<ViewChoice> out;
  for (const VisemeView& v : viseme->views) out.push_back({v.view, viseme->lips});
  return out;
}

}  // namespace vl::tutor
