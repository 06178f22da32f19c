// Geometric checks of a head's mouth shared by the head's tests and the reshaped talkers' tests
// (not part of vl_head): the lips' points and triangles near the midline, how far they part or
// pass through each other, the incisors' opening, and teeth inside the skin. Each takes the head
// whose mesh it judges (the canonical head, or one built with a talker's shape).
//   float gap = testing::max_midline_gap_mm(head, mesh);          // 0 when every column touches
//   std::size_t n = testing::teeth_inside_skin(head, mesh, &where);
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"

namespace vl::head::testing {

/// Is skin vertex i part of one lip (upper or lower side) near the midline? `front_only` keeps
/// the contact loop and the outer vermilion; otherwise the inner lip and border count too.
bool is_lip_vertex(const Head& head, const HeadMesh& m, std::uint32_t i, bool upper, float half_width, bool front_only);
std::vector<glm::vec3> lip_points(const Head& head, const HeadMesh& m, bool upper, float half_width, bool front_only);
/// Triangles with all three corners on one lip.
std::vector<std::array<glm::vec3, 3>> lip_triangles(const Head& head, const HeadMesh& m, bool upper, float half_width);
/// Distance from p to triangle abc (closest point by regions, Ericson 2005, 5.1.5).
float point_triangle_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);
/// Interpenetration of the lips (mm): the largest height by which a lower-lip front vertex lies
/// above an upper-lip front vertex at the same (x, z) (within 0.75 mm); negative when apart.
struct LipOverlap { float worst_mm = -1e9f; glm::vec3 upper{0.0f}, lower{0.0f}; };
LipOverlap lip_overlap(const Head& head, const HeadMesh& m);
/// The widest opening between the lips along the midline region (mm): for each lower-lip column
/// with |x| <= 10 mm, the closest any of its front vertices comes to the upper lip's surface;
/// the maximum over the columns. 0 when every column touches.
float max_midline_gap_mm(const Head& head, const HeadMesh& m);
/// Bilabial closure: in every 2 mm slice across the midline region (|x| <= 10 mm), the nearest
/// any lower-lip vermilion vertex comes to the upper lip's surface; the worst slice (mm).
float worst_closure_slice_mm(const Head& head, const HeadMesh& m);
/// Vertical distance between the upper central incisors' lowest point and the lower centrals' highest.
float incisor_gap(const Head& head, const HeadMesh& m);
/// Number of tooth (and gum) vertices inside the closed skin surface (in the lips' or face's flesh),
/// by ray parity along +z against the skin triangles; `where` gets the first one's position.
std::size_t teeth_inside_skin(const Head& head, const HeadMesh& m, std::string* where);

}  // namespace vl::head::testing
