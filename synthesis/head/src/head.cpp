// vl::head::Head: assembles the mesh (skin, teeth, tongue, eyes, palate, velum, pharyngeal wall) with OpenMesh, computes the
// parameter fields once, and deforms per frame in one linear pass over the vertices followed
// by the lip contact clamp (over the ~800 lip vertices near the midline) and the normals.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "builder.hpp"
#include "palate.hpp"
#include "shaping.hpp"
#include <glm/common.hpp>

#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/head_parameters.hpp"

namespace vl::head {

static_assert(kParamCount == kHeadParameters.size(), "Param lists the head's parameters of head_parameters.hpp");

std::string_view param_name(Param p) { return kHeadParameters[static_cast<std::size_t>(p)].name; }

void compute_normals(HeadMesh& mesh) {
  const auto& pos = mesh.positions_mm;
  mesh.normals.assign(pos.size(), glm::vec3(0.0f));
  const std::size_t nt = mesh.indices.size();
  for (std::size_t t = 0; t < nt; t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::vec3 n = face_normal(pos[a], pos[b], pos[c]);
    mesh.normals[a] += n;
    mesh.normals[b] += n;
    mesh.normals[c] += n;
  }
  for (auto& n : mesh.normals) n = unit_normal(n);
}

Head::Impl::ParamValues Head::Impl::to_params(std::span<const double> set_values) const {
  ParamValues v;
  const std::size_t n = std::min(set_values.size(), set_to_param.size());
  for (std::size_t k = 0; k < n; ++k) {
    const auto p = static_cast<std::size_t>(set_to_param[k]);
    if (set_side[k] != Side::Right) v.v[p] = set_values[k];
    if (set_side[k] != Side::Left) v.right[p] = set_values[k];
  }
  return v;
}

Head::Impl::FrameValues Head::Impl::frame_values(const ParamValues& v) const {
  FrameValues f;
  for (std::size_t k = 0; k < kParamCount; ++k) {
    f.value[k] = static_cast<float>(v.v[k]);
    f.value_right[k] = static_cast<float>(v.right[k]);
  }
  const float angle = static_cast<float>(v.v[static_cast<std::size_t>(Param::JawRotation)] * std::numbers::pi / 180.0);
  f.jaw_cos = std::cos(angle);
  f.jaw_sin = std::sin(angle);
  return f;
}

void Head::Impl::deform_params(const ParamValues& v, HeadMesh& out) const {
  const std::size_t n = base.positions_mm.size();
  if (out.positions_mm.size() != n || out.indices.size() != base.indices.size()) out = base;
  const FrameValues f = frame_values(v);
  glm::vec3* dst = out.positions_mm.data();
  if (any_sided) {
    for (std::size_t i = 0; i < n; ++i) dst[i] = deformed_vertex_as<true>(i, f);
  } else {
    for (std::size_t i = 0; i < n; ++i) dst[i] = deformed_vertex_as<false>(i, f);
  }
  apply_lip_contact(out);
  const Range tongue = part_vertices[static_cast<std::size_t>(Part::Tongue)];
  apply_tongue_collision(std::span<glm::vec3>(out.positions_mm).subspan(tongue.begin, tongue.size()));
  if (shape) {
    // Another talker (shape.cpp): the canonical frame carried over vertex by vertex, then the
    // lips kept from passing through each other on the talker's own lips.
    for (std::size_t i = 0; i < n; ++i) dst[i] = carried(i, dst[i]);
    apply_lip_contact(out);
  }
  compute_normals(out);
}

void Head::Impl::build_lip_contact() {
  const SkinLayout& L = skin;
  // From 5 inner-lip rings behind the edge (where the lips can meet when pressed) out to the
  // vermilion border.
  const int first = L.contact_ring - 5, last = L.border_ring + 1;
  lip_contact_stride = static_cast<std::uint32_t>(last - first);
  lip_contact_lower.clear();
  lip_contact_upper.clear();
  lip_contact_weight.clear();
  // Lower-lip columns are N/2+1 .. N-1 (sin phi < 0); column N-j is the upper column at the
  // same rest x (the rings are symmetric in phi -> -phi). The corner columns 0 and N/2 belong
  // to both lips and are left alone; towards the corners (where the two lips are one fold of
  // flesh) the constraint fades out between |x| = 16 and 22 mm so the lens of the mouth keeps
  // its pointed corners.
  for (int j = L.columns / 2 + 1; j < L.columns; ++j) {
    const int mirror = L.columns - j;
    const float x = std::abs(base.positions_mm[L.ring_vertex(L.contact_ring, j)].x);
    const float t = std::clamp((x - 16.0f) / 6.0f, 0.0f, 1.0f);
    const float w = 1.0f - t * t * (3.0f - 2.0f * t);
    if (w <= 0.0f) continue;
    lip_contact_weight.push_back(w);
    for (int r = first; r < last; ++r) {
      lip_contact_lower.push_back(L.ring_vertex(r, j));
      lip_contact_upper.push_back(L.ring_vertex(r, mirror));
    }
  }
}

glm::vec3 Head::Impl::lip_contact_clamped(glm::vec3 p, const glm::vec3* upper, std::size_t col) const {
  // The contact surface at p.z: the upper lip's lower envelope (its (y, z) polyline
  // interpolated at p.z), and in front of any upper-lip point no higher than that point:
  // a lower lip pushed up and forward presses flat under the upper lip instead of riding
  // up its front (the running minimum over the upper points behind p).
  const std::size_t stride = lip_contact_stride;
  float limit = std::numeric_limits<float>::max();
  for (std::size_t k = 0; k < stride; ++k) {
    const glm::vec3 a = upper[k];
    if (a.z <= p.z) limit = std::min(limit, a.y);
    if (k + 1 == stride) break;
    const glm::vec3 b = upper[k + 1];
    const float z0 = std::min(a.z, b.z), z1 = std::max(a.z, b.z);
    if (p.z < z0 || p.z > z1 || z1 - z0 < 1e-6f) continue;
    limit = std::min(limit, a.y + (b.y - a.y) * (p.z - a.z) / (b.z - a.z));
  }
  if (p.y > limit) p.y -= lip_contact_weight[col] * (p.y - limit);
  return p;
}

void Head::Impl::apply_lip_contact(HeadMesh& out) const {
  glm::vec3* pos = out.positions_mm.data();
  const std::size_t stride = lip_contact_stride;
  std::vector<glm::vec3> upper(stride);  // the clamp moves lower-lip vertices only
  for (std::size_t col = 0; col < lip_contact_weight.size(); ++col) {
    const std::uint32_t* up = &lip_contact_upper[col * stride];
    const std::uint32_t* lo = &lip_contact_lower[col * stride];
    for (std::size_t k = 0; k < stride; ++k) upper[k] = pos[up[k]];
    for (std::size_t i = 0; i < stride; ++i) pos[lo[i]] = lip_contact_clamped(pos[lo[i]], upper.data(), col);
  }
}

namespace {

// Landmarks measured on the canonical neutral mesh (rather than copied from the sculpt's
// constants): the vertices are kept, so a talker's landmarks are the same vertices on its mesh.
void measure_landmarks(Head::Impl& im) {
  const HeadMesh& m = im.neutral;
  glm::vec3 chin(0, 0, -1e9f), nose(0, 0, -1e9f), brow(0, 0, -1e9f);
  const Range skin = im.part_vertices[static_cast<std::size_t>(Part::Skin)];
  for (std::uint32_t i = skin.begin; i < skin.end; ++i) {
    if (im.info[i].zone != Zone::Skin) continue;
    const glm::vec3 p = m.positions_mm[i];
    if (p.z > nose.z) { nose = p; im.nose_vertex = i; }
    if (std::abs(p.x) > 1.0f) continue;
    if (p.y < -20.0f && p.y > -70.0f && p.z > -20.0f && (chin.z < -1e8f || p.y < chin.y)) { chin = p; im.chin_vertex = i; }
    if (p.y > 65.0f && p.y < 90.0f && p.z > brow.z) { brow = p; im.brow_vertex = i; }
  }
}

// The landmarks' positions on the head's final neutral mesh (the talker's, for a shaped head).
void place_landmarks(Head::Impl& im) {
  const HeadMesh& m = im.neutral;
  const SkinLayout& L = im.skin;
  const glm::vec3 up = m.positions_mm[L.ring_vertex(L.contact_ring, L.columns / 4)];
  const glm::vec3 lo = m.positions_mm[L.ring_vertex(L.contact_ring, 3 * L.columns / 4)];
  Anatomy& a = im.anatomy;
  a.mouth_centre_mm = 0.5f * (up + lo);
  a.chin_mm = m.positions_mm[im.chin_vertex];
  a.nose_tip_mm = m.positions_mm[im.nose_vertex];
  a.brow_mm = m.positions_mm[im.brow_vertex];
  a.bounds_min_mm = glm::vec3(1e9f);
  a.bounds_max_mm = glm::vec3(-1e9f);
  for (const glm::vec3& p : m.positions_mm) {
    a.bounds_min_mm = glm::min(a.bounds_min_mm, p);
    a.bounds_max_mm = glm::max(a.bounds_max_mm, p);
  }
}

}  // namespace

void HeadOptions::validate() const {
  if (!(midline_blend_mm >= 0.0) || !std::isfinite(midline_blend_mm))
    throw OptionError("midline_blend_mm", "must be a number >= 0, got " + std::to_string(midline_blend_mm));
  if (shape && shape->positions_mm.empty()) throw OptionError("shape", "has no vertex positions");
}

Head::Head(const ParameterSet& set, const HeadOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  Impl& im = *impl_;
  const std::string src = set.source_path().empty() ? set.name() : set.source_path().string();
  // Which sides each Param is given for: a sided parameter is given as <name> or as both
  // <name>_left and <name>_right, never a mixture.
  std::array<int, kParamCount> given{};  // bit 0: both, 1: left, 2: right
  for (const ParameterSpec& spec : set.parameters()) {
    const HeadParameterMatch m = match_head_parameter(spec.name);
    if (m.parameter == nullptr) {
      std::string known;
      for (const HeadParameter& hp : kHeadParameters) known += (known.empty() ? "" : ", ") + std::string(hp.name) + (hp.sided ? "[_left|_right]" : "");
      throw InputError(src, "parameters." + spec.name + ": the head has no such parameter (known: " + known + ")");
    }
    const auto found = static_cast<std::size_t>(m.parameter - kHeadParameters.data());
    const int bit = m.side == Side::Both ? 1 : m.side == Side::Left ? 2 : 4;
    if (given[found] & bit) throw InputError(src, "parameters." + spec.name + ": given twice");
    given[found] |= bit;
    im.set_to_param.push_back(static_cast<int>(found));
    im.set_side.push_back(m.side);
    im.neutral_values.push_back(spec.neutral);
  }
  for (std::size_t k = 0; k < kParamCount; ++k) {
    const std::string name(kHeadParameters[k].name);
    if ((given[k] & 1) && (given[k] & 6))
      throw InputError(src, "parameters." + name + ": given both for the two sides together and as " + name + "_left / " + name + "_right");
    if ((given[k] & 6) == 2 || (given[k] & 6) == 4)
      throw InputError(src, "parameters." + name + ((given[k] & 2) ? "_left" : "_right") + ": its other side, " + name +
                                ((given[k] & 2) ? "_right" : "_left") + ", is missing");
    im.sided[k] = (given[k] & 6) == 6;
    im.any_sided = im.any_sided || im.sided[k];
  }
  Builder b;
  build_skin(b, im);
  build_teeth(b, im);
  build_gums(b, im);
  build_tongue(b, im);
  build_eyes(b, im);
  build_palate(b, im);
  build_pharynx(b, im);
  im.base = b.flatten();
  im.info = std::move(b.info);
  // Triangle ranges per part follow from the vertex ranges (faces were added part by part).
  std::uint32_t tri = 0;
  const std::size_t nt = im.base.triangle_count();
  for (std::size_t part = 0; part < kPartCount; ++part) {
    const Range vr = im.part_vertices[part];
    const std::uint32_t first = tri;
    while (tri < nt && im.base.indices[3 * tri] >= vr.begin && im.base.indices[3 * tri] < vr.end) ++tri;
    im.part_triangles[part] = Range{first, tri};
  }
  build_fields(im);
  if (im.any_sided) {
    // The midline compromise (seed section 5): near the midline a vertex takes a weighted
    // average of the two sides' displacements, the weight of the far side falling to 0 at
    // midline_blend_mm; 0 blends nothing (the halves part at the midline).
    const double t = options.midline_blend_mm;
    im.left_share.resize(im.base.positions_mm.size());
    for (std::size_t i = 0; i < im.left_share.size(); ++i) {
      const double x = im.base.positions_mm[i].x;
      im.left_share[i] = static_cast<float>(t > 0.0 ? shaping::smoothstep(-t, t, x) : (x > 0.0 ? 1.0 : x < 0.0 ? 0.0 : 0.5));
    }
  }
  im.build_roof();
  im.build_liner();
  im.build_lip_contact();
  im.deform_params(im.to_params(im.neutral_values), im.neutral);
  measure_landmarks(im);
  im.rest = im.base;
  build_landmarks(im);
  if (options.shape) {
    im.build_shape(options.shape);
    im.deform_params(im.to_params(im.neutral_values), im.neutral);
  }
  place_landmarks(im);
}

Head::~Head() = default;
Head::Head(Head&&) noexcept = default;
Head& Head::operator=(Head&&) noexcept = default;

const HeadMesh& Head::neutral() const { return impl_->neutral; }
const HeadMesh& Head::rest() const { return impl_->rest; }

void Head::deform(std::span<const double> values, HeadMesh& out) const {
  impl_->deform_params(impl_->to_params(values), out);
}

glm::vec3 Head::mouth_centre_mm() const { return impl_->anatomy.mouth_centre_mm; }
glm::vec3 Head::eye_centre_mm(bool right) const {
  const Range eye = impl_->part_vertices[static_cast<std::size_t>(right ? Part::EyeRight : Part::EyeLeft)];
  return impl_->carried(eye.begin, impl_->anatomy.eye_centre_mm[right ? 0 : 1]);
}
glm::vec3 Head::chin_mm() const { return impl_->anatomy.chin_mm; }
glm::vec3 Head::nose_tip_mm() const { return impl_->anatomy.nose_tip_mm; }
glm::vec3 Head::brow_mm() const { return impl_->anatomy.brow_mm; }
glm::vec3 Head::upper_incisor_edge_mm() const {
  const glm::dvec3 central = upper_tooth_edge_mm(0);  // the left central incisor's edge centre
  return impl_->carried(impl_->skull_anchor(), glm::vec3(0.0f, static_cast<float>(central.y), static_cast<float>(central.z)));
}
glm::vec3 Head::upper_first_molar_mm(bool left) const {
  glm::dvec3 m = upper_tooth_edge_mm(5);
  if (!left) m.x = -m.x;
  return impl_->carried(impl_->skull_anchor(), glm::vec3(m));
}
const TriangleSet& Head::roof_surface() const { return impl_->shape ? impl_->shape->roof : impl_->roof; }
std::span<const std::uint32_t> Head::tongue_triangle_indices() const {
  const Range r = impl_->part_triangles[static_cast<std::size_t>(Part::Tongue)];
  return std::span<const std::uint32_t>(impl_->base.indices).subspan(3u * r.begin, 3u * r.size());
}
glm::vec3 Head::palate_point_mm(double along, double across) const {
  return impl_->carried(impl_->skull_anchor(), glm::vec3(palate_shape().oral(along, across)));
}
glm::vec3 Head::palate_normal(double along, double across) const {
  const glm::vec3 n(palate_shape().oral_normal(along, across));
  if (!impl_->shape) return n;
  // Normals go through the inverse transpose of the local map (a scaled rotation for the skull).
  return glm::normalize(glm::transpose(glm::inverse(impl_->shape->jacobian[impl_->skull_anchor()])) * n);
}
glm::vec3 Head::bounds_min_mm() const { return impl_->anatomy.bounds_min_mm; }
glm::vec3 Head::bounds_max_mm() const { return impl_->anatomy.bounds_max_mm; }

}  // namespace vl::head
