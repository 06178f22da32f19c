// The canonical talking head: a procedurally modelled mesh (skin, lips, teeth, tongue, eyes,
// mouth cavity, hard palate and velum, posterior pharyngeal wall) in millimetres, moved by the
// control parameters of a parameter set.
//
// Coordinates: millimetres; +x to the viewer's right when facing the head, +y up, +z out of the
// face towards the viewer; origin at the midline point where the lips meet at rest.
//
// Each parameter acts by one of the seed's mechanisms (seed sections 1-2): rotation about the
// jaw pivot axis with smooth weights (jaw_rotation; lower teeth and tongue follow), translation
// with smooth falloff (lip raising, jaw thrust, mouth width), or per-vertex coefficient vectors
// scaled by the value (patch morph: rounding, retraction, protrusion, tuck, roll, cheek hollow,
// philtrum indent, velum opening), and for the tongue B-spline control points moved by the tongue parameters
// (seed section 4.2; the surface is linear in its control points, so each parameter is again a
// fixed vector per vertex; docs/formats.md "The tongue"). Weights and vectors are computed
// once in the constructor; deform() is one linear pass over the vertices, then a lip contact constraint (seed section 4.3: parts do not
// interpenetrate) moves any lower-lip vertex that rose above the upper lip down onto it, so
// /p b m/ targets may overshoot into a press and still close without passing through.
//
//   vl::ParameterSet set = vl::ParameterSet::load(...);
//   vl::head::Head head(set);
//   vl::head::HeadMesh mesh = head.neutral();
//   std::vector<double> values = ...;              // one per set parameter, set order, set units
//   head.deform(values, mesh);                     // positions and normals updated
//
// Sides: a set may give the lip and cheek parameters per side, as upper_lip_raise_left and
// upper_lip_raise_right (head_parameters.hpp says which may be); each half of the face then
// moves by its own value, blended across the midline (HeadOptions::midline_blend_mm).
//
// The roof of the mouth (hard palate, upper gums and teeth) never moves; collision handling and
// synthetic EPG read it once:
//   const vl::head::TriangleSet& roof = head.roof_surface();
//   glm::vec3 electrode = head.palate_point_mm(0.3, -0.5), n = head.palate_normal(0.3, -0.5);
//
// VertexSubset computes the same positions and normals for a few chosen vertices (stage-1
// marker fitting deforms ~500 times per frame and needs ~20 vertices):
//   vl::head::VertexSubset markers(head, {812, 1301});
//   vl::head::SubsetMesh sub;
//   markers.deform(values, sub);                   // sub.positions_mm[0] == mesh.positions_mm[812]
//
// Another talker (seed section 6): vl_reshape maps the canonical mesh onto a target head and
// writes a talker file; the head built with that shape speaks with the same mechanisms:
//   vl::head::HeadOptions options;
//   options.shape = std::make_shared<vl::head::HeadShape>(vl::reshape::read_talker("ann.json").shape);
//   vl::head::Head ann(set, options);              // neutral(), deform(), landmarks: Ann's
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/triangle_set.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::head {

enum class Material : std::uint8_t { Skin, Lips, Teeth, Tongue, Cavity, EyeWhite, Iris, Pupil, Gums, Palate, Count };

/// Indexed triangle mesh ready to draw: per-vertex position, normal and material.
struct HeadMesh {
  std::vector<glm::vec3> positions_mm;
  std::vector<glm::vec3> normals;
  std::vector<Material> materials;          ///< per vertex
  std::vector<std::uint32_t> indices;       ///< 3 per triangle, counter-clockwise seen from outside
  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// A talker's own rest geometry (seed section 6, Figure 14): the canonical mesh's vertices moved
/// onto another head, every parameter at 0, with the canonical connectivity unchanged (made by
/// vl_reshape, stored in a talker file, docs/formats.md "Talker files").
struct HeadShape {
  std::vector<glm::vec3> positions_mm;  ///< one per vertex of the canonical mesh, head frame (formats.md §4)
  std::string topology_sha256;          ///< Head::topology_sha256() of the canonical head it was made from
  std::string source;                   ///< where it was read from, for errors ("ann.json")
  std::string sha256;                   ///< of that file: what clip.json records as head_sha256
};

/// How the head is built from a set.
struct HeadOptions {
  /// The midline compromise for parameters a set gives per side (<name>_left, <name>_right; seed
  /// section 5, Figure 13): within this distance of the midline (x = 0) a vertex moves by a
  /// blend of the two sides' displacements, the left's share a smoothstep in x from 0 at
  /// -midline_blend_mm through 0.5 on the midline to 1 at +midline_blend_mm. 0: no compromise
  /// (each half moves by its own side's value, and the face tears at the midline). Ignored by a
  /// symmetric set, which deforms exactly as without sides.
  double midline_blend_mm = 8.0;
  /// Another talker's rest geometry (null: the canonical head). The head then rests in that
  /// shape and every articulation is the canonical one carried over vertex by vertex: each
  /// vertex's canonical displacement (jaw rotation, lip terms, tongue, velum, the lip contact
  /// and the tongue collision included) times the reshape's local linear map at that vertex
  /// (head.cpp, "Speaking with another talker's shape"), then the lip contact again on the new
  /// shape. A shape made for another canonical mesh is an InputError naming its source.
  std::shared_ptr<const HeadShape> shape;
  /// Throws vl::OptionError naming the field (negative or not a number).
  void validate() const;
};

/// A named landmark of the head (docs/formats.md "Head landmarks"): a fixed weighted sum of mesh
/// vertices, so that it can be found on any mesh of the same connectivity (a deform() output, a
/// reshaped talker) as sum weight * positions[vertex].
struct HeadLandmark {
  std::string name;                                       ///< "nose_tip", "lip_corner_left", ...
  std::vector<std::pair<std::uint32_t, float>> anchor;    ///< vertices and weights (summing to 1)
  glm::vec3 position_mm{0.0f};                            ///< on the head's rest mesh
  glm::vec3 on(std::span<const glm::vec3> positions_mm) const;
};

/// What a vertex of the head is, for reshaping it onto another talker (vl_reshape): the face
/// follows the target's surface; the lips and the mouth's inside follow the mouth; teeth,
/// tongue, palate, velum and pharynx move with the mouth as one rigid piece; each eye alone.
enum class Region : std::uint8_t { Face, Lips, MouthCavity, Teeth, Gums, Tongue, EyeRight, EyeLeft, Palate, Velum, Pharynx };

class Head {
 public:
  /// Builds the neutral mesh and the per-parameter weights for `set`'s parameters. A parameter
  /// the head does not know, a sided parameter given for one side only, or given both per side
  /// and for both sides, is an InputError naming it.
  explicit Head(const ParameterSet& set, const HeadOptions& options = {});
  ~Head();
  Head(Head&&) noexcept;
  Head& operator=(Head&&) noexcept;

  /// Mesh at every parameter's neutral value.
  const HeadMesh& neutral() const;
  /// Mesh at every parameter 0 (the sculpt, or the talker's shape): what reshaping maps and what
  /// landmarks are placed on.
  const HeadMesh& rest() const;
  /// SHA-256 (hex) of the mesh's connectivity (vertex count, triangle indices): the same for
  /// every Head of this software, whatever the set or shape. A talker file records it.
  std::string topology_sha256() const;
  /// The named landmarks on the rest mesh (docs/formats.md "Head landmarks"): mouth_centre,
  /// lip_corner_right/left, upper_lip, lower_lip, nose_tip, brow, chin, eye_right/left (pupils),
  /// ear_right/left, head_top, back_of_head. "right" is the head's own right (x < 0).
  const std::vector<HeadLandmark>& landmarks() const;
  /// Per vertex: its Region.
  std::vector<Region> vertex_regions() const;
  /// Per vertex of the mouth's pocket (MouthCavity and Lips): how far out along the pocket it
  /// lies, 0 at the back of the cavity, 1 at the vestibule (where the inner lip starts, in front
  /// of the teeth), 2 at the vermilion border, in equal steps per ring between; 0 elsewhere.
  std::vector<float> pocket_depths() const;
  /// The point inside the head from which the face's skin rings were cast onto the sculpt
  /// (skin.cpp): every Face vertex of the canonical head is the outermost point of its surface
  /// along the ray from here, so the face is star-shaped about it. Reshaping projects from it.
  glm::vec3 skin_centre_mm() const;
  /// The talker's shape the head was built with (null: canonical).
  const std::shared_ptr<const HeadShape>& shape() const;
  /// Sets out's positions and normals for `values` (one per set parameter, in set order).
  void deform(std::span<const double> values, HeadMesh& out) const;

  /// Landmarks for framing and for tests (neutral positions, measured on the built mesh; for a
  /// head built with a talker's shape, the talker's).
  /// mouth_centre: midway between the upper and lower lip edges at the midline.
  glm::vec3 mouth_centre_mm() const;
  /// Eyeball centre; `right` is the head's own right eye, on the viewer's left (x < 0).
  glm::vec3 eye_centre_mm(bool right) const;
  glm::vec3 chin_mm() const;       ///< menton: lowest midline point of the chin's front (z > -20 mm)
  glm::vec3 nose_tip_mm() const;   ///< most forward skin point
  glm::vec3 brow_mm() const;       ///< most forward midline skin point between the eyebrows
  /// Upper teeth, fixed with the skull (landmarks for registering measured tongues): the midline
  /// point of the upper central incisors' incisal edges, and the centre of the occlusal surface
  /// of the upper first molar on the head's left (x > 0) or right.
  glm::vec3 upper_incisor_edge_mm() const;
  glm::vec3 upper_first_molar_mm(bool left) const;
  /// The roof of the mouth the tongue may touch, for collision handling and synthetic EPG (seed
  /// section 4.3): the hard palate's oral surface, the lingual side of the upper gums, and the
  /// lingual and occlusal/incisal faces of the upper teeth, all facing into the mouth. Fixed:
  /// no parameter moves the palate, the upper gums or the upper teeth.
  const TriangleSet& roof_surface() const;
  /// How far `point_mm` lies below the roof of the mouth along the line from the collision
  /// liner's origin through it (seed section 4.3; the line the tongue is corrected along): 0 on
  /// the roof (a tongue vertex the collision pass put there), positive inside the mouth. Empty
  /// where that line meets no roof (the open back and bottom of the mouth). One liner lookup, so
  /// cheap enough to ask for every tongue vertex of every frame (the tutor's contact colouring).
  std::optional<double> roof_gap_mm(const glm::vec3& point_mm) const;
  /// A point of the hard palate's oral surface (the vault the tongue touches), for electrode
  /// placement: `along` 0 just behind the upper central incisors (at the gum line) .. 1 at the
  /// hard/soft palate junction, equal steps in z (the palate is 46 mm long); `across` -1 at the
  /// gum line on the head's right (x < 0, the viewer's left) .. 0 on the midline .. 1 at the gum
  /// line on its left. Values outside are clamped. The mesh's palate vertices lie on this surface.
  glm::vec3 palate_point_mm(double along, double across) const;
  /// Unit normal of the palate's oral surface at (along, across), pointing down into the mouth.
  glm::vec3 palate_normal(double along, double across) const;
  /// The tongue's triangles within HeadMesh::indices (3 per triangle, the same vertex indices),
  /// for what looks at the tongue alone (synthetic EPG's contact test, its volume).
  std::span<const std::uint32_t> tongue_triangle_indices() const;

  /// Axis-aligned bounds of the neutral mesh (all parts).
  glm::vec3 bounds_min_mm() const;
  glm::vec3 bounds_max_mm() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }   ///< for geometric tests inside the library

 private:
  std::unique_ptr<Impl> impl_;
};

/// Positions and normals of chosen vertices, bit-identical to Head::deform's at those vertices
/// (the same per-vertex code: linear terms, jaw blend, lip contact, tongue collision,
/// area-weighted normals), from
/// only the vertices they depend on: the chosen ones, their triangles' other corners (normals),
/// and for a lower-lip vertex under the contact constraint its column's upper-lip vertices.
/// Holds a pointer to the head's internals: the Head must outlive it (moving the Head is fine).
struct SubsetMesh {
  std::vector<glm::vec3> positions_mm;  ///< per chosen vertex, in the order given
  std::vector<glm::vec3> normals;       ///< per chosen vertex
  std::vector<glm::vec3> support_mm;    ///< working storage: every vertex evaluated
};

class VertexSubset {
 public:
  /// `vertices` may repeat; an index the head does not have throws std::out_of_range.
  VertexSubset(const Head& head, std::vector<std::uint32_t> vertices);
  const std::vector<std::uint32_t>& vertices() const { return vertices_; }
  /// How many vertices one deform() evaluates (the chosen ones and what they depend on).
  std::size_t support_size() const { return support_.size(); }
  /// Sets out's positions and normals for `values` (one per set parameter, in set order).
  void deform(std::span<const double> values, SubsetMesh& out) const;

 private:
  const Head::Impl* impl_;
  std::vector<std::uint32_t> vertices_;
  std::vector<std::uint32_t> slot_;          ///< per chosen vertex: its index in support_
  std::vector<std::uint32_t> support_;       ///< mesh vertex of each evaluated vertex
  // Normals: per distinct chosen vertex (support_ indices 0..normal_start_.size()-2), its
  // triangles in mesh order as support_ indices of their corners (a, b, c).
  std::vector<std::uint32_t> normal_start_;
  std::vector<std::uint32_t> normal_corners_;
  // Lip contact: per column touched, the column and its upper-lip vertices (support_ indices),
  // then the touched lower-lip vertices of that column.
  struct ContactColumn {
    std::uint32_t column = 0;
    std::vector<std::uint32_t> upper, lower;
  };
  std::vector<ContactColumn> contact_;
  std::vector<std::uint32_t> tongue_;  ///< support_ indices of tongue vertices (collision)
};

/// Volume enclosed by the tongue of `mesh` (a mesh of `head`: its neutral() or a deform()
/// output), mm^3, by the divergence theorem over the tongue's closed, outward-oriented triangles:
/// V = 1/6 sum a . (b x c). About 4,000 triangles: cheap enough per frame. The tongue
/// parameters conserve it to first order (tongue.cpp), so it stays near the neutral volume
/// (within 10 % at every phoneme target of the bundled sets, head_test). A mesh of another
/// size is std::invalid_argument.
double tongue_volume_mm3(const Head& head, const HeadMesh& mesh);

}  // namespace vl::head
