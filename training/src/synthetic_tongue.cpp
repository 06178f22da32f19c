// Synthetic measured tongues (synthetic_tongue.hpp).
#include "visemelab/training/synthetic_tongue.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace vl::training {

std::vector<TongueSample> tongue_surface_samples(const head::TongueModel& model, const std::vector<double>& values, TongueDataKind kind) {
  std::vector<glm::dvec3> p;
  model.evaluate(values, p);
  const std::vector<std::uint32_t>& tri = model.triangles();
  std::vector<glm::dvec3> normal(p.size(), glm::dvec3(0.0));
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    const glm::dvec3 n = glm::cross(p[tri[k + 1]] - p[tri[k]], p[tri[k + 2]] - p[tri[k]]);
    for (std::size_t m = 0; m < 3; ++m) normal[tri[k + m]] += n;
  }
  for (glm::dvec3& n : normal) n = glm::normalize(n);
  std::vector<TongueSample> out;
  if (kind == TongueDataKind::Contour) {
    for (std::size_t k = 0; k < tri.size(); k += 3)
      for (std::size_t e = 0; e < 3; ++e) {
        const std::uint32_t ia = tri[k + e], ib = tri[k + (e + 1) % 3];
        const glm::dvec3 a = p[ia], b = p[ib];
        const glm::dvec3 n = normal[ia] + normal[ib];
        // Each crossing edge once (ia < ib), on the upper surface (both ends' normals).
        if ((a.x < 0.0) != (b.x < 0.0) && ia < ib && glm::normalize(n).y > 0.3) {
          const double t = a.x / (a.x - b.x);
          out.push_back({ia, ib, t, a + (b - a) * t, glm::normalize(glm::dvec3(0.0, n.y, n.z))});
        }
      }
  } else {
    // "Facing up": the vertex normal's y above 0.3 (within ~72 degrees of straight up).
    for (std::uint32_t i = 0; i < p.size(); ++i)
      if (kind == TongueDataKind::Surface || normal[i].y > 0.3) out.push_back({i, i, 0.0, p[i], normal[i]});
  }
  return out;
}

std::vector<glm::dvec3> synthetic_tongue_points(const head::TongueModel& model, const std::vector<double>& values, TongueDataKind kind,
                                                const SyntheticTongueOptions& options, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // noise_mm 0 gives the exact points (a normal distribution needs a positive deviation).
  std::normal_distribution<double> noise(0.0, options.noise_mm > 0.0 ? options.noise_mm : 1.0);
  const double noise_scale = options.noise_mm > 0.0 ? 1.0 : 0.0;
  std::vector<glm::dvec3> out;
  for (const TongueSample& s : tongue_surface_samples(model, values, kind)) {
    if (options.missing_fraction > 0.0 && u(rng) < options.missing_fraction) continue;
    glm::dvec3 n = noise_scale * glm::dvec3(noise(rng), noise(rng), noise(rng));
    if (kind == TongueDataKind::Contour) n.x = 0.0;  // traced in the mid-sagittal plane
    out.push_back(s.point_mm + n);
  }
  return out;
}

std::vector<double> hidden_tongue_values(const ParameterSet& set, Phoneme phoneme, double fraction, std::mt19937_64& rng) {
  std::vector<double> v;
  for (std::size_t k = 0; k < set.parameter_count(); ++k) {
    const ParameterSpec& s = set.parameters()[k];
    double x = set.definition(phoneme, k).target;
    if (s.name.rfind("tongue_", 0) == 0)
      x = std::clamp(x + std::uniform_real_distribution<double>(-fraction, fraction)(rng) * s.range(), s.min, s.max);
    v.push_back(x);
  }
  return v;
}

}  // namespace vl::training
