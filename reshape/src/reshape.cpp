// The reshape (reshape.hpp; seed section 6). Why each step is as it is:
//
// - Alignment by the landmarks' similarity (Umeyama), not by the meshes' bounding boxes or an ICP
//   on the surfaces: the operator's landmarks are the only correspondence a scan of unknown pose,
//   extent (a neck cut anywhere, hair) and units gives; three or more of them fix rotation,
//   translation and scale. The scale is what reveals units: heads vary by far less than a factor
//   two, so a ratio near 10 or 0.1 is a file in centimetres or tenths of a millimetre.
// - Shepard interpolation in 3-D of the landmarks' residual displacements (Shepard 1968, power 2)
//   before projecting: the seed applies "the weighted influence of each landmark" so that the
//   features are in register when the rays are cast; the residuals of a least-squares
//   similarity average zero, so far from every landmark the field moves nothing on average, and
//   it is flat at each landmark, which moves a feature (a nose, a lip corner) as a whole.
// - Radial projection from the head's skin centre (the point the canonical skin was cast from,
//   about which the canonical face is star-shaped): "each source vertex [goes to] the location of
//   the projected target model to which [it] projects" and is recorded as barycentric
//   coordinates on that target triangle (seed). The number of crossings on each ray is the
//   visibility test; the patches it rejects are "stretched to fit the new boundaries" (seed) by
//   a harmonic fill of the projection's offsets over the mesh, which is smooth and exact at the
//   boundary.
// - Lips, mouth, eyes apart: projecting the lips radially would send the inner lip and the
//   cavity (behind the lip line, inside the head) out onto the face and tear the slit between the
//   lips open or shut; so the lips move with the registered mouth (the Shepard field, which takes
//   the lip corners and mouth centre onto the target's) and take on the face's projection offsets
//   at the vermilion border through a second Shepard field over the border, fading to nothing
//   at the vestibule; upper and lower lip at the slit are 0.4 mm apart and so move alike. The
//   teeth, tongue, palate, velum, pharynx and the cavity's back move as one rigid piece with the
//   mouth centre, so every relation inside the mouth (the bite, the tongue against the roof,
//   the velum against the pharyngeal wall) is the canonical one exactly; the cavity's front
//   blends from that piece to the lips. Each eye moves with its pupil landmark.
#include "visemelab/reshape/reshape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/reshape/shepard.hpp"
#include "visemelab/reshape/spherical_projection.hpp"

namespace vl::reshape {
namespace {

using glm::dvec3;
using head::Region;

std::size_t index_of(const Landmarks& l, const std::string& name) {
  for (std::size_t k = 0; k < l.size(); ++k)
    if (l[k].name == name) return k;
  throw std::logic_error("reshape: the head has no landmark " + name);
}

/// What the size ratio says about the target's units.
std::string units_hint(double ratio) {
  struct Unit { double ratio; const char* what; };
  const Unit units[] = {{0.1, "centimetres (scale it by 10)"}, {0.001, "metres (scale it by 1000)"},
                        {10.0, "tenths of a millimetre (scale it by 0.1)"}, {1000.0, "micrometres (scale it by 0.001)"},
                        {1.0 / 25.4, "inches (scale it by 25.4)"}};
  for (const Unit& u : units)
    if (std::abs(std::log(ratio / u.ratio)) < std::log(1.6)) return std::string(": are its coordinates in ") + u.what + "?";
  return ": its coordinates are not in millimetres, or the landmarks are not on a head";
}

/// Harmonic fill: every free vertex's value becomes the mean of its neighbours' (Gauss-Seidel),
/// the fixed ones held.
void harmonic_fill(std::vector<dvec3>& value, const std::vector<std::uint8_t>& free, const std::vector<std::vector<std::uint32_t>>& nbrs) {
  std::vector<std::uint32_t> unknown;
  for (std::uint32_t v = 0; v < free.size(); ++v)
    if (free[v] && !nbrs[v].empty()) unknown.push_back(v);
  if (unknown.empty()) return;
  for (int it = 0; it < 20000; ++it) {
    double change = 0.0;
    for (std::uint32_t v : unknown) {
      dvec3 sum(0.0);
      for (std::uint32_t u : nbrs[v]) sum += value[u];
      const dvec3 next = sum / static_cast<double>(nbrs[v].size());
      change = std::max(change, glm::length(next - value[v]));
      value[v] = next;
    }
    if (change < 1e-5) break;
  }
}

}  // namespace

void ReshapeOptions::validate() const {
  if (!(min_size_ratio > 0.0) || !(max_size_ratio > min_size_ratio) || !std::isfinite(max_size_ratio))
    throw OptionError("min_size_ratio", "must be > 0 and below max_size_ratio");
  if (!(max_landmark_residual_mm > 0.0)) throw OptionError("max_landmark_residual_mm", "must be > 0");
  if (!(max_landmark_off_surface_mm > 0.0)) throw OptionError("max_landmark_off_surface_mm", "must be > 0");
  if (!(shepard_power > 0.0) || !std::isfinite(shepard_power)) throw OptionError("shepard_power", "must be a number > 0");
  if (!(max_folded_share >= 0.0 && max_folded_share <= 1.0)) throw OptionError("max_folded_share", "must be in [0, 1]");
  if (!(max_region_folded_share >= 0.0 && max_region_folded_share <= 1.0))
    throw OptionError("max_region_folded_share", "must be in [0, 1]");
  if (!(min_projected_share >= 0.0 && min_projected_share <= 1.0)) throw OptionError("min_projected_share", "must be in [0, 1]");
}

ReshapeResult reshape(const head::Head& canonical, const TargetMesh& target, const Landmarks& marked, const ReshapeSources& sources,
                      const ReshapeOptions& options) {
  options.validate();
  if (canonical.shape()) throw std::invalid_argument("reshape: the head given is already reshaped; give the canonical head");
  const std::string& lsrc = sources.landmarks;
  const std::vector<head::HeadLandmark>& heads = canonical.landmarks();
  const Landmarks given = matched_landmarks(marked, heads, lsrc);
  const std::size_t nl = heads.size();

  // 1. Alignment.
  std::vector<dvec3> from, to;
  for (std::size_t k = 0; k < nl; ++k) {
    from.push_back(given[k].position);
    to.push_back(dvec3(heads[k].position_mm));
  }
  Similarity align;
  try {
    align = fit_similarity(from, to);
  } catch (const std::invalid_argument&) {
    throw InputError(lsrc, "the landmarks lie on one line (or one point): they cannot place the target");
  }
  ReshapeResult out;
  out.size_ratio = 1.0 / align.scale;
  if (out.size_ratio < options.min_size_ratio || out.size_ratio > options.max_size_ratio)
    throw InputError(lsrc, "the landmarks make the target head " + format_fixed(out.size_ratio, out.size_ratio < 0.1 ? 4 : 2) +
                               " times the size of the canonical head in millimetres (a head is " + format_fixed(options.min_size_ratio, 1) +
                               " to " + format_fixed(options.max_size_ratio, 1) + " times it)" + units_hint(out.size_ratio));
  std::vector<dvec3> residual(nl);
  double sum2 = 0.0;
  for (std::size_t k = 0; k < nl; ++k) {
    residual[k] = align.apply(from[k]) - to[k];
    sum2 += glm::dot(residual[k], residual[k]);
  }
  for (std::size_t k = 0; k < nl; ++k)
    if (glm::length(residual[k]) > options.max_landmark_residual_mm)
      throw InputError(lsrc, "landmark '" + given[k].name + "' lies " + format_fixed(glm::length(residual[k]) * out.size_ratio, 1) +
                                 " mm from where the other landmarks put it: is it marked on the right point (left and right are the "
                                 "head's own, the viewer's right and left)?");
  out.similarity_rms_mm = std::sqrt(sum2 / static_cast<double>(nl)) * out.size_ratio;

  TargetMesh aligned = target;
  for (dvec3& p : aligned.positions) p = align.apply(p);
  for (std::size_t t = 0; t < aligned.indices.size(); ++t)
    if (aligned.indices[t] >= aligned.positions.size()) throw InputError(sources.target, "a triangle names a vertex it does not have");

  // 2. Feature registration.
  const ShepardField field(to, residual, options.shepard_power);
  const head::HeadMesh& rest = canonical.rest();
  const std::size_t n = rest.positions_mm.size();
  const std::vector<Region> region = canonical.vertex_regions();
  const std::vector<float> depth = canonical.pocket_depths();
  std::vector<dvec3> x(n), moved(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = dvec3(rest.positions_mm[i]);
    moved[i] = x[i] + field.at(x[i]);
  }

  // 3. The face, projected.
  const dvec3 centre(canonical.skin_centre_mm());
  const SphericalProjection projection(aligned, centre);
  enum : std::uint8_t { kNotFace, kProjected, kFolded, kMissed };
  std::vector<std::uint8_t> status(n, kNotFace);
  std::vector<dvec3> offset(n, dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    if (region[i] != Region::Face) continue;
    ++out.face_vertices;
    const RayCrossings r = projection.cast(moved[i] - centre);
    if (r.crossings == 1) {
      const std::uint32_t* tri = &aligned.indices[3 * r.outermost->triangle];
      const dvec3 w = r.outermost->barycentric;
      const dvec3 hit = w.x * aligned.positions[tri[0]] + w.y * aligned.positions[tri[1]] + w.z * aligned.positions[tri[2]];
      offset[i] = hit - moved[i];
      status[i] = kProjected;
      ++out.projected;
    } else {
      status[i] = r.crossings == 0 ? kMissed : kFolded;
      ++(r.crossings == 0 ? out.missed : out.folded);
    }
  }
  // The visibility test's verdict, by the landmark nearest each face vertex.
  std::vector<RegionReport> regions(nl);
  for (std::size_t k = 0; k < nl; ++k) regions[k].landmark = heads[k].name;
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] == kNotFace) continue;
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < nl; ++k) {
      const double d = glm::distance(x[i], to[k]);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    RegionReport& r = regions[best];
    ++r.face_vertices;
    r.folded += status[i] == kFolded;
    r.missed += status[i] == kMissed;
  }
  for (const RegionReport& r : regions)
    if (r.folded + r.missed > 0) out.not_star_shaped.push_back(r);
  std::sort(out.not_star_shaped.begin(), out.not_star_shaped.end(),
            [](const RegionReport& a, const RegionReport& b) { return a.folded + a.missed > b.folded + b.missed; });
  auto describe = [](const RegionReport& r) {
    const double share = static_cast<double>(r.folded + r.missed) / static_cast<double>(std::max<std::size_t>(r.face_vertices, 1));
    return "near '" + r.landmark + "' " + format_fixed(100.0 * share, 0) + "% of the rays from the head's centre (" + std::to_string(r.folded) +
           " crossing the target more than once, " + std::to_string(r.missed) + " through a hole)";
  };
  // Folds are what make a target not star-shaped; holes are only missing surface.
  std::vector<RegionReport> by_folds = out.not_star_shaped;
  std::sort(by_folds.begin(), by_folds.end(), [](const RegionReport& a, const RegionReport& b) { return a.folded > b.folded; });
  for (const RegionReport& r : by_folds)
    if (r.face_vertices >= 20 && static_cast<double>(r.folded) > options.max_region_folded_share * static_cast<double>(r.face_vertices))
      throw InputError(sources.target, "is not star-shaped about the head's centre " + describe(r) +
                                           ": smooth or cut away that part, or check the landmarks there");
  const auto face = static_cast<double>(out.face_vertices);
  if (static_cast<double>(out.folded) > options.max_folded_share * face)
    throw InputError(sources.target, "is far from star-shaped about the head's centre: " + format_fixed(100.0 * static_cast<double>(out.folded) / face, 0) +
                                         "% of the face's rays cross it more than once, most " + describe(by_folds.front()));
  if (static_cast<double>(out.projected) < options.min_projected_share * face)
    throw InputError(sources.target, "covers only " + format_fixed(100.0 * static_cast<double>(out.projected) / face, 0) +
                                         "% of the face's rays from the head's centre (" + std::to_string(out.missed) +
                                         " pass through holes): is the whole head there, and are the landmarks on it?");
  // Unprojected patches stretched over from their projected surroundings.
  {
    std::vector<std::vector<std::uint32_t>> nbrs(n);
    for (std::size_t t = 0; t + 2 < rest.indices.size(); t += 3)
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t a = rest.indices[t + static_cast<std::size_t>(c)], b = rest.indices[t + static_cast<std::size_t>((c + 1) % 3)];
        if (status[a] == kNotFace || status[b] == kNotFace) continue;
        nbrs[a].push_back(b);
        nbrs[b].push_back(a);
      }
    std::vector<std::uint8_t> free(n, 0);
    for (std::size_t i = 0; i < n; ++i) free[i] = status[i] == kFolded || status[i] == kMissed;
    harmonic_fill(offset, free, nbrs);
  }

  // 4. Lips, mouth and eyes.
  const dvec3 mouth_shift = residual[index_of(given, "mouth_centre")];
  const dvec3 eye_shift[2] = {residual[index_of(given, "eye_right")], residual[index_of(given, "eye_left")]};
  std::vector<dvec3> border_points, border_offsets;
  for (std::size_t i = 0; i < n; ++i)
    if (region[i] == Region::Face && depth[i] >= 2.0f) {
      border_points.push_back(x[i]);
      border_offsets.push_back(offset[i]);
    }
  for (const char* fixed_point : {"mouth_centre", "lip_corner_right", "lip_corner_left"}) {
    border_points.push_back(to[index_of(given, fixed_point)]);
    border_offsets.push_back(dvec3(0.0));
  }
  const ShepardField lip_field(border_points, border_offsets, options.shepard_power);
  std::vector<dvec3> result(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (region[i]) {
      case Region::Face: result[i] = moved[i] + offset[i]; break;
      case Region::Lips: result[i] = moved[i] + (static_cast<double>(depth[i]) - 1.0) * lip_field.at(x[i]); break;
      case Region::MouthCavity: result[i] = x[i] + mouth_shift + static_cast<double>(depth[i]) * (moved[i] - x[i] - mouth_shift); break;
      case Region::EyeRight: result[i] = x[i] + eye_shift[0]; break;
      case Region::EyeLeft: result[i] = x[i] + eye_shift[1]; break;
      default: result[i] = x[i] + mouth_shift;  // teeth, gums, tongue, palate, velum, pharynx
    }
  }

  // 5. Back to the target's size; what the result is.
  out.positions_mm.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.positions_mm[i] = glm::vec3(result[i] * out.size_ratio);
  out.target_to_head = Similarity{1.0, align.rotation, align.translation * out.size_ratio};
  for (std::size_t k = 0; k < nl; ++k) {
    out.landmarks.push_back({heads[k].name, dvec3(heads[k].on(out.positions_mm))});
    out.target_landmarks.push_back({heads[k].name, out.target_to_head.apply(given[k].position)});
    const double e = glm::distance(out.landmarks[k].position, out.target_landmarks[k].position);
    out.landmark_max_error_mm = std::max(out.landmark_max_error_mm, e);
    // A landmark the face's projection places ends on the target where its ray meets it: far
    // from the marked point, the point is not on this surface.
    if (e > options.max_landmark_off_surface_mm)
      throw InputError(lsrc, "landmark '" + heads[k].name + "' lies " + format_fixed(e, 1) + " mm from the target's surface (" + sources.target +
                                 ") along its ray from the head's centre: is it marked on this mesh?");
  }
  for (std::size_t t = 0; t + 2 < rest.indices.size(); t += 3) {
    const std::uint32_t a = rest.indices[t], b = rest.indices[t + 1], c = rest.indices[t + 2];
    const dvec3 n0 = glm::cross(x[b] - x[a], x[c] - x[a]);
    const dvec3 p[3] = {dvec3(out.positions_mm[a]), dvec3(out.positions_mm[b]), dvec3(out.positions_mm[c])};
    const dvec3 n1 = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (0.5 * glm::length(n1) < 1e-6 && 0.5 * glm::length(n0) >= 1e-6) ++out.degenerate_triangles;
    else if (glm::dot(n0, n1) < 0.0) ++out.flipped_triangles;
  }
  return out;
}

}  // namespace vl::reshape
