// Speaking with another talker's shape (seed section 6; HeadOptions::shape).
//
// A talker's shape gives every vertex of the canonical mesh a new rest position. Rather than
// rebuilding the parameter fields on the new positions (they are sculpted from the canonical
// head's own landmarks in millimetres: the jaw field's planes, the lip regions' falloff radii,
// the cheek centres, the tongue's B-spline and the liner's cells would all have to be re-derived
// and re-tuned for every talker), the canonical deformation is computed as before and each
// vertex's displacement is carried over through the reshape's local linear map there:
//   talker_i(values) = rest_i + J_i (canonical_i(values) - canonical_rest_i).
// J_i is the least-squares linear map taking the canonical 1-ring edges of vertex i to the
// talker's (sum over the edges e -> f of |J e - f|^2), completed in the normal direction by
// mapping the canonical normal to the talker's scaled by the edges' mean stretch. A part the
// reshape moved by one similarity (the teeth, tongue, palate, velum and pharynx as one rigid
// piece; each eye) gets exactly that similarity's linear part, so the part deforms exactly as
// a scaled copy of the canonical one: the jaw's rotation, the tongue's shapes and the tongue's
// collision with the roof (seed section 4.3) are preserved to rounding, with no liner of the
// talker's own. The face and lips get the local stretch and turn of the reshape: a chin twice
// as long opens twice as far. The lip contact is applied again on the talker's lips, since
// neighbouring lip vertices may have been stretched differently.
#include <cmath>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "head_impl.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl::head {

std::string head_topology_sha256(const HeadMesh& m) {
  std::string bytes = "visemelab.head-topology.v1 vertices " + std::to_string(m.positions_mm.size()) + " triangles " +
                      std::to_string(m.triangle_count()) + "\n";
  const std::size_t header = bytes.size();
  bytes.resize(header + 4 * m.indices.size());
  for (std::size_t k = 0; k < m.indices.size(); ++k) {
    const std::uint32_t v = m.indices[k];
    const unsigned char le[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v >> 16),
                                 static_cast<unsigned char>(v >> 24)};
    std::memcpy(&bytes[header + 4 * k], le, 4);
  }
  return sha256_hex(bytes);
}

std::string Head::topology_sha256() const { return head_topology_sha256(impl_->base); }

const std::shared_ptr<const HeadShape>& Head::shape() const {
  static const std::shared_ptr<const HeadShape> none;
  return impl_->shape ? impl_->shape->shape : none;
}

void Head::Impl::build_shape(std::shared_ptr<const HeadShape> s) {
  const std::size_t n = base.positions_mm.size();
  const std::string src = s->source.empty() ? std::string("head shape") : s->source;
  if (s->positions_mm.size() != n)
    throw InputError(src, "has " + std::to_string(s->positions_mm.size()) + " vertex positions; this canonical head has " +
                              std::to_string(n) + " (it was made for another version of the head: reshape again)");
  const std::string topology = head_topology_sha256(base);
  if (s->topology_sha256 != topology)
    throw InputError(src, "was made for another canonical head (its topology_sha256 " + s->topology_sha256 + " is not this head's " +
                              topology + "): reshape the talker again");
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 p = s->positions_mm[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(src, "vertex " + std::to_string(i) + ": position is not a finite number");
  }
  rest = base;
  rest.positions_mm = s->positions_mm;
  compute_normals(rest);

  // Per vertex: A = sum f e^T, B = sum e e^T over its triangles' edges from it.
  std::vector<glm::dmat3> A(n, glm::dmat3(0.0)), B(n, glm::dmat3(0.0));
  std::vector<double> e2(n, 0.0), f2(n, 0.0);
  const auto& P = base.positions_mm;
  const auto& Q = rest.positions_mm;
  for (std::size_t t = 0; t + 2 < base.indices.size(); t += 3)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = base.indices[t + static_cast<std::size_t>(c)];
      for (int o = 1; o <= 2; ++o) {
        const std::uint32_t u = base.indices[t + static_cast<std::size_t>((c + o) % 3)];
        const glm::dvec3 e = glm::dvec3(P[u]) - glm::dvec3(P[v]), f = glm::dvec3(Q[u]) - glm::dvec3(Q[v]);
        A[v] += glm::outerProduct(f, e);
        B[v] += glm::outerProduct(e, e);
        e2[v] += glm::dot(e, e);
        f2[v] += glm::dot(f, f);
      }
    }
  ShapeMap map;
  map.shape = std::move(s);
  map.jacobian.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double stretch = e2[i] > 0.0 ? std::sqrt(f2[i] / e2[i]) : 1.0;
    // Normal completion, weighted like the tangent directions (B's two tangent eigenvalues are
    // about e2 / 2 each).
    const double w = 0.5 * e2[i];
    const glm::dvec3 nc(base.normals[i]), nt(rest.normals[i]);
    const glm::dmat3 lhs = A[i] + w * stretch * glm::outerProduct(nt, nc);
    const glm::dmat3 rhs = B[i] + w * glm::outerProduct(nc, nc);
    const double det = glm::determinant(rhs);
    map.jacobian[i] = (e2[i] > 0.0 && std::abs(det) > 1e-12 * w * w * w) ? glm::mat3(lhs * glm::inverse(rhs))
                                                                          : glm::mat3(static_cast<float>(stretch));
  }
  shape = std::move(map);
  // The roof never moves: carried over once with the skull's map.
  shape->roof = roof;
  for (glm::vec3& p : shape->roof.positions_mm) p = carried(skull_anchor(), p);
  for (HeadLandmark& l : landmarks) l.position_mm = l.on(rest.positions_mm);
}

}  // namespace vl::head
