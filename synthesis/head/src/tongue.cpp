// The tongue: a closed surface defined by B-spline curves (seed section 4.2, "a polygon surface
// defined by sagittal and coronal b-spline curves ... control points moved singly and in pairs
// by speech articulation control parameters"; front, middle and back coronal sections blended
// along the tongue).
//
// Construction (u along the tongue, 0 = root .. 1 = tip; v around a coronal section):
//   upper mid-sagittal curve  D(u) = sum_i N_i(u) D_i      (i = 0..8: root R, D1..D7, tip T)
//   lower mid-sagittal curve  F(u) = sum_i N_i(u) F_i      (i = 0..8: root R, F1..F7, tip T)
//     N_i: clamped uniform cubic B-spline basis, knots 0,0,0,0,1/6,..,5/6,1,1,1,1. D7 and F7
//     are the pair just above and below the tip (the seed's points E and F): moving them
//     forward extends the tip, moving them towards each other thins it.
//   coronal section: a closed periodic cubic B-spline over 12 ring control points
//     Q_j(u) = base_j(u) + t(u) sum_s b_s(u) K_sj       (s = back, middle, front)
//     base_j = D(u) for the upper controls (j = 0 top midline, 1, 2, 10, 11), F(u) for the lower
//     ones (4..8, 6 = bottom midline), (D + F)/2 for the lateral margins (3, 9); K_sj are the
//     coronal profiles' offsets (x, y) of section s; b_s(u) the quadratic Bernstein weights
//     (1-u')^2, 2u'(1-u'), u'^2 with u' = clamp((u - 0.15)/0.85), a partition of unity that
//     blends back, middle and front; t(u) a fixed taper (1 - s^2 over the last 45 % towards the
//     tip and the first 20 % towards the root) that closes the surface onto R and T.
//   vertex (u, v) = sum_j beta(v - j) Q_j(u)   (beta: centred cubic B-spline, j mod 12)
// The seed's Baldi has "9 sagittal and 3*7 coronal parameters"; here the sagittal curves have 9
// control points each and every coronal section 7 independent ones (j = 0..6; 7..11 mirror
// 5..1). Every vertex is a fixed linear combination of the 52 control points (R, D1..D7,
// T, F1..F7 and the 3 x 12 coronal offsets):  p = sum_k w_k C_k,  the weights w_k depending on
// (u, v) only. A parameter moves control points linearly, C_k += value * dC_k, so its effect on
// a vertex is the fixed vector  sum_k w_k dC_k : the fields (fields.cpp) store it as an ordinary
// entry, deform() stays one linear pass and VertexSubset stays exact.
//
// Volume: a parameter's control-point motion is its primary motion plus a compensation
// (narrowing, thickening, raising the sides) whose amount is solved here so that the tongue's
// volume does not change to first order: dV = sum_vertices delta_i . g_i, with
// g_i = 1/6 sum over i's triangles (a = i, b, c counter-clockwise) of b x c (the derivative of
// the divergence-theorem volume 1/6 sum a . (b x c)). The seed (section 4.4) likewise keeps the
// tongue volume constant while fitting.
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "builder.hpp"

namespace vl::head {
namespace {

using glm::dvec3;

constexpr int kRings = 58, kCols = 36;     // 58 x 36 + 2 poles = 2,090 vertices
constexpr int kSagittal = 9;               // control points per mid-sagittal curve
constexpr int kCoronal = 12;               // ring control points per coronal section
constexpr int kSections = 3;               // back, middle, front
enum Section { kBack = 0, kMiddle = 1, kFront = 2 };
// Control point indices: R, D1..D7, T, F1..F7, then K[s][j].
constexpr int kRoot = 0, kTip = 8, kFloor0 = 8;  // F_i is index kFloor0 + i for i = 1..7
constexpr int kOffsets = 16;
constexpr int kControls = kOffsets + kSections * kCoronal;  // 52
constexpr int upper_index(int i) { return i; }                       // i = 0 (R) .. 8 (T)
constexpr int lower_index(int i) { return i == 0 || i == 8 ? i : kFloor0 + i; }
constexpr int offset_index(int s, int j) { return kOffsets + s * kCoronal + j; }
enum class Base { Upper, Margin, Lower };
constexpr Base base_of(int j) {
  return (j == 3 || j == 9) ? Base::Margin : (j >= 4 && j <= 8) ? Base::Lower : Base::Upper;
}

// Tongue parameters: the consecutive Params TongueTipHeight .. TongueDorsumBunch.
constexpr std::size_t kTongueParams = static_cast<std::size_t>(Param::TongueDorsumBunch) + 1 - static_cast<std::size_t>(Param::TongueTipHeight);
constexpr std::size_t tp(Param p) { return static_cast<std::size_t>(p) - static_cast<std::size_t>(Param::TongueTipHeight); }

/// Clamped uniform cubic B-spline basis N_0..N_8 at u in [0, 1] (Cox-de Boor).
std::array<double, kSagittal> sagittal_basis(double u) {
  constexpr int n = kSagittal, p = 3;
  std::array<double, n + p + 1> knot{};
  for (int k = 0; k < n + p + 1; ++k) knot[k] = std::clamp((k - p) / double(n - p), 0.0, 1.0);
  std::array<double, n + p> N{};
  u = std::clamp(u, 0.0, 1.0);
  for (int k = 0; k < n + p; ++k) N[k] = (u >= knot[k] && u < knot[k + 1]) ? 1.0 : 0.0;
  if (u >= 1.0) N[n - 1] = 1.0;  // the clamped end belongs to the last span
  for (int d = 1; d <= p; ++d)
    for (int k = 0; k + d < n + p; ++k) {
      double v = 0.0;
      if (knot[k + d] > knot[k]) v += (u - knot[k]) / (knot[k + d] - knot[k]) * N[k];
      if (knot[k + d + 1] > knot[k + 1]) v += (knot[k + d + 1] - u) / (knot[k + d + 1] - knot[k + 1]) * N[k + 1];
      N[k] = v;
    }
  std::array<double, n> out{};
  for (int k = 0; k < n; ++k) out[k] = N[k];
  return out;
}
/// Centred uniform cubic B-spline (support [-2, 2]).
double beta(double x) {
  x = std::abs(x);
  if (x < 1.0) return 2.0 / 3.0 - x * x + 0.5 * x * x * x;
  if (x < 2.0) return (2.0 - x) * (2.0 - x) * (2.0 - x) / 6.0;
  return 0.0;
}
double taper(double u) {
  if (u > 0.55) { const double s = (u - 0.55) / 0.45; return 1.0 - s * s; }
  if (u < 0.2) { const double s = (0.2 - u) / 0.2; return 1.0 - s * s; }
  return 1.0;
}
std::array<double, kSections> section_weights(double u) {
  const double w = std::clamp((u - 0.15) / 0.85, 0.0, 1.0);
  return {(1.0 - w) * (1.0 - w), 2.0 * w * (1.0 - w), w * w};
}
/// u of grid ring r (0..kRings-1), denser towards both poles.
double ring_u(int r) { return 0.5 - 0.5 * std::cos(std::numbers::pi * (r + 1.0) / (kRings + 1.0)); }

using Weights = std::array<double, kControls>;
/// The fixed weights w_k of the vertex at (u, v) (v in ring-control units, 0..12).
Weights vertex_weights(double u, double v) {
  Weights w{};
  const auto N = sagittal_basis(u);
  const auto b = section_weights(u);
  const double t = taper(u);
  for (int j = 0; j < kCoronal; ++j) {
    double d = std::fmod(v - j + 1.5 * kCoronal, double(kCoronal)) - 0.5 * kCoronal;  // in [-6, 6)
    const double bj = beta(d);
    if (bj == 0.0) continue;
    for (int i = 0; i < kSagittal; ++i) {
      switch (base_of(j)) {
        case Base::Upper: w[upper_index(i)] += bj * N[i]; break;
        case Base::Lower: w[lower_index(i)] += bj * N[i]; break;
        case Base::Margin: w[upper_index(i)] += 0.5 * bj * N[i]; w[lower_index(i)] += 0.5 * bj * N[i]; break;
      }
    }
    for (int s = 0; s < kSections; ++s) w[offset_index(s, j)] += bj * t * b[s];
  }
  return w;
}

using Controls = std::array<dvec3, kControls>;
/// Sets coronal offset j of section s and its mirror image 12 - j (x negated).
void set_offset(Controls& c, int s, int j, dvec3 value) {
  c[offset_index(s, j)] = value;
  c[offset_index(s, (kCoronal - j) % kCoronal)] = dvec3(-value.x, value.y, value.z);
}
void add_offset(Controls& c, int s, int j, dvec3 value) {
  set_offset(c, s, j, c[offset_index(s, j)] + value);
}
void add_pair(Controls& c, int i, dvec3 upper, dvec3 lower) {  // D_i and F_i
  c[upper_index(i)] += upper;
  if (lower_index(i) != upper_index(i)) c[lower_index(i)] += lower;
}

/// The neutral control points (mm). Mid-sagittal points are offsets from the tip T =
/// anatomy.tongue_tip_mm; the tongue is ~53 mm long and ~44 mm wide, filling the lower dental
/// arch (a real adult tongue is 45-50 mm wide: its margins rest on the lingual faces of the
/// lower molars and premolars, here touching them by less than 1 mm, head_test) with its
/// margins below the molars' occlusal level, so that tongue_sides_height lifts them against
/// the upper molars' lingual gums and the palate's lateral walls.
Controls neutral_controls(const Anatomy& a) {
  const dvec3 tip(a.tongue_tip_mm);
  Controls c{};
  auto at = [&](double dy, double dz) { return tip + dvec3(0.0, dy, dz); };
  c[kRoot] = at(-11.0, -50.0);
  // Upper: from the root up the pharyngeal surface, over the dorsum, to the tip.
  const double upper[7][2] = {{-3.5, -55.5}, {3.5, -50.5}, {5.5, -41.0}, {5.0, -29.0},
                              {4.0, -18.0}, {2.8, -8.5}, {1.8, 0.0}};
  // Lower: the floor from the root forward under the blade to just below the tip.
  const double lower[7][2] = {{-14.5, -43.0}, {-14.5, -35.0}, {-13.5, -28.0}, {-12.0, -20.0},
                              {-10.0, -12.0}, {-6.0, -5.5}, {-2.4, 0.0}};
  for (int i = 1; i <= 7; ++i) {
    c[upper_index(i)] = at(upper[i - 1][0], upper[i - 1][1]);
    c[lower_index(i)] = at(lower[i - 1][0], lower[i - 1][1]);
  }
  c[kTip] = tip;
  // Coronal profiles (x, y offsets from their base): a convex dorsum falling to rounded lateral
  // margins and a narrower, flatter underside (the front and middle clear the lingual faces of
  // the lower canines and premolars, which reach down to y = -9 mm). Half-widths of the back,
  // middle and front sections (the margins, control 3, lie 1.1 times as far out).
  const double half_width[kSections] = {23.0, 17.5, 14.0};
  for (int s = 0; s < kSections; ++s) {
    const double W = half_width[s];
    set_offset(c, s, 0, dvec3(0.0, 0.9, 0.0));
    set_offset(c, s, 1, dvec3(0.45 * W, 0.3, 0.0));
    set_offset(c, s, 2, dvec3(0.85 * W, -1.2, 0.0));
    set_offset(c, s, 3, dvec3(1.1 * W, 2.0, 0.0));
    set_offset(c, s, 4, dvec3(0.7 * W, 1.0, 0.0));
    set_offset(c, s, 5, dvec3(0.35 * W, -0.2, 0.0));
    set_offset(c, s, 6, dvec3(0.0, -0.3, 0.0));
  }
  return c;
}

/// dC per unit of one parameter: the primary motion and the compensation shape whose amount
/// is solved for volume.
struct Motion {
  Controls primary{}, compensation{};
};

/// Scales the x offsets of the given sections (a narrowing of -1 per unit when added).
void narrow(Controls& d, const Controls& neutral, std::initializer_list<int> sections) {
  for (int s : sections)
    for (int j = 0; j < kCoronal; ++j) d[offset_index(s, j)] += dvec3(-neutral[offset_index(s, j)].x, 0.0, 0.0);
}

/// Raises the underside (the lower coronal controls 5-7, the bottom midline most) of each
/// section by w[s] per unit: a compensation that keeps the tongue's width and upper surface.
void underside_up(Controls& d, const double (&w)[kSections]) {
  const dvec3 Y(0, 1, 0);
  for (int s = 0; s < kSections; ++s) {
    add_offset(d, s, 5, 0.6 * w[s] * Y);
    add_offset(d, s, 6, 1.0 * w[s] * Y);
  }
}

std::array<Motion, kTongueParams> parameter_motions(const Controls& n) {
  std::array<Motion, kTongueParams> m{};
  const dvec3 Y(0, 1, 0), Z(0, 0, 1);
  // tongue_tip_height (mm): the tip pair and the blade up, fading over D6..D4 (the front
  // ~20 mm); compensated by narrowing the whole tongue a little.
  {
    Controls& d = m[tp(Param::TongueTipHeight)].primary;
    d[kTip] += Y;
    const double w[] = {0.0, 0.0, 0.0, 0.0, 0.1, 0.35, 0.75, 1.0};
    for (int i = 4; i <= 7; ++i) add_pair(d, i, w[i] * Y, w[i] * Y);
    // The underside of the body rises (not a narrowing: the raised blade of /t d n/ keeps the
    // full width of its sides against the upper gums, the lateral seal of the stops).
    underside_up(m[tp(Param::TongueTipHeight)].compensation, {1.0, 1.0, 1.0});
  }
  // tongue_tip_advance (mm): the tip and the blade (D5..D7, F5..F7) forward rigidly, so the
  // tip keeps its shape, the body behind them less and less down to 0.3 at the root (the whole
  // tongue pushed forward and stretched a little: a stretch of 0.7 of the value spread over the
  // length loses less volume at large values, second order, than a stretch of the blade); the stretched middle and back
  // narrow (narrowing the front instead would make a long advance pointed).
  {
    Controls& d = m[tp(Param::TongueTipAdvance)].primary;
    d[kTip] += Z;
    d[kRoot] += 0.3 * Z;
    const double w[] = {0.0, 0.4, 0.5, 0.65, 0.8, 1.0, 1.0, 1.0};
    for (int i = 1; i <= 7; ++i) add_pair(d, i, w[i] * Z, w[i] * Z);
    narrow(m[tp(Param::TongueTipAdvance)].compensation, n, {kBack, kMiddle});
  }
  // tongue_body_height (mm): the dorsum (D2..D6) up, the floor under it 1.34 times as much
  // (the floor of the mouth lifts with the body; the floor's coronal profile is narrower than
  // the dorsum's, so this keeps the volume to first order by itself: the narrowing of the
  // middle and back that remains as the compensation is ~0.01 % per mm, and the raised body
  // keeps its full width against the upper molars for /k g ng/ and /iy/).
  {
    Controls& d = m[tp(Param::TongueBodyHeight)].primary;
    const double w[] = {0.0, 0.15, 0.45, 0.85, 1.0, 0.8, 0.4, 0.1};
    for (int i = 1; i <= 7; ++i) add_pair(d, i, w[i] * Y, 1.34 * w[i] * Y);
    narrow(m[tp(Param::TongueBodyHeight)].compensation, n, {kBack, kMiddle});
  }
  // tongue_body_advance (mm): the body (D2..D6, F2..F6) forward, the root half as much.
  {
    Controls& d = m[tp(Param::TongueBodyAdvance)].primary;
    d[kRoot] += 0.5 * Z;
    const double w[] = {0.5, 0.55, 0.75, 0.95, 1.0, 0.85, 0.5, 0.2};
    for (int i = 1; i <= 7; ++i) add_pair(d, i, w[i] * Z, w[i] * Z);
    d[kTip] += 0.1 * Z;
    narrow(m[tp(Param::TongueBodyAdvance)].compensation, n, {kBack, kMiddle});
  }
  // tongue_tip_width (mm, + wider): the front section's x offsets scaled by 1 + value / W_front
  // (W_front its half-width), which changes the width of the tip (its front 8 mm, where the
  // front section's blending weight and the taper are below 1) by about `value` (head_test
  // measures it); the tip thickens (narrower) or thins (wider) to keep the volume.
  {
    Controls& d = m[tp(Param::TongueTipWidth)].primary;
    const double W = n[offset_index(kFront, 3)].x / 1.1;
    for (int j = 0; j < kCoronal; ++j) d[offset_index(kFront, j)] += dvec3(n[offset_index(kFront, j)].x / W, 0.0, 0.0);
    Controls& c = m[tp(Param::TongueTipWidth)].compensation;
    for (int j : {0, 1, 2}) add_offset(c, kFront, j, Y);
    for (int j : {4, 5, 6}) add_offset(c, kFront, j, -Y);
  }
  // tongue_groove (mm): the top midline controls of the front and middle sections down (the
  // back a third as much); the sides of the dorsum rise to keep the volume.
  {
    Controls& d = m[tp(Param::TongueGroove)].primary;
    const double w[kSections] = {0.35, 1.0, 1.0};
    for (int s = 0; s < kSections; ++s) {
      add_offset(d, s, 0, -1.15 * w[s] * Y);
      add_offset(d, s, 1, -0.45 * w[s] * Y);
    }
    Controls& c = m[tp(Param::TongueGroove)].compensation;
    for (int s = 0; s < kSections; ++s) {
      add_offset(c, s, 2, w[s] * Y);
      add_offset(c, s, 3, 0.6 * w[s] * Y);
    }
  }
  // tongue_sides_height (mm): the lateral margins up and out along the whole tongue, as a
  // whole (the upper-lateral, margin and lower-lateral controls 2-4 move alike, the underside
  // control 5 beside the midline 0.4 as far in both directions), so that the cross-section's
  // area has no second-order term of its own (the polygon area's cross terms
  // dx_i dy_(i+1) - dx_(i+1) dy_i cancel pair by pair); the underside rises to keep the volume
  // (falls when the margins are lowered, as for /l/), keeping the width that reaches the upper
  // molars' lingual gums.
  {
    // Rising, the margins also spread outward (kSpread mm per mm), over the lower molars'
    // lingual cusps towards the upper molars' lingual gums and the palate's lateral walls.
    constexpr double kSpread = 0.3;
    Controls& d = m[tp(Param::TongueSidesHeight)].primary;
    const double w[kSections] = {1.0, 1.0, 0.9};
    for (int s = 0; s < kSections; ++s) {
      add_offset(d, s, 2, w[s] * dvec3(kSpread, 1.0, 0.0));
      add_offset(d, s, 3, w[s] * dvec3(kSpread, 1.0, 0.0));
      add_offset(d, s, 4, w[s] * dvec3(kSpread, 1.0, 0.0));
      add_offset(d, s, 5, w[s] * dvec3(0.4 * kSpread, 0.4, 0.0));
    }
    underside_up(m[tp(Param::TongueSidesHeight)].compensation, w);
  }
  // tongue_root_advance (mm): the root and the pharyngeal surface (R, D1, F1, then D2, F2,
  // D3, F3 less) forward; the back section narrows.
  {
    Controls& d = m[tp(Param::TongueRootAdvance)].primary;
    d[kRoot] += Z;
    const double w[] = {1.0, 1.0, 0.6, 0.25};
    for (int i = 1; i <= 3; ++i) add_pair(d, i, w[i] * Z, w[i] * Z);
    narrow(m[tp(Param::TongueRootAdvance)].compensation, n, {kBack});
  }
  // tongue_dorsum_bunch (fraction; 1 = fully bunched): the tongue shortens along its length and
  // heaps up in the middle (the dorsum D3..D5 up to 5 mm, the tip pair drawn back 4 mm, the root
  // forward 2 mm), as for a bunched /r/; the middle narrows to keep the volume.
  {
    Controls& d = m[tp(Param::TongueDorsumBunch)].primary;
    d[kRoot] += 2.0 * Z;
    d[kTip] += dvec3(0.0, 0.5, -4.0);
    const dvec3 up[] = {{}, {0, 0.5, 2.0}, {0, 1.5, 2.5}, {0, 4.0, 1.5}, {0, 5.0, 0.0},
                        {0, 3.5, -2.0}, {0, 1.5, -3.0}, {0, 0.6, -4.0}};
    const dvec3 lo[] = {{}, {0, 0.0, 2.0}, {0, 0.5, 2.5}, {0, 1.0, 1.5}, {0, 1.0, 0.0},
                        {0, 1.0, -2.0}, {0, 0.5, -3.0}, {0, 0.4, -4.0}};
    for (int i = 1; i <= 7; ++i) add_pair(d, i, up[i], lo[i]);
    narrow(m[tp(Param::TongueDorsumBunch)].compensation, n, {kMiddle, kBack});
  }
  return m;
}

/// The grid's weights, in the tongue part's vertex order (pole0 = root, rings, pole1 = tip).
std::vector<Weights> grid_weights() {
  std::vector<Weights> w;
  w.reserve(kRings * kCols + 2);
  w.push_back(vertex_weights(0.0, 0.0));
  for (int r = 0; r < kRings; ++r)
    for (int c = 0; c < kCols; ++c) w.push_back(vertex_weights(ring_u(r), double(kCoronal) * c / kCols));
  w.push_back(vertex_weights(1.0, 0.0));
  return w;
}

dvec3 evaluate(const Weights& w, const Controls& c) {
  dvec3 p(0.0);
  for (int k = 0; k < kControls; ++k) p += w[k] * c[k];
  return p;
}

}  // namespace

void build_tongue(Builder& b, Head::Impl& impl) {
  const Controls c = neutral_controls(impl.anatomy);
  const std::vector<Weights> w = grid_weights();
  Builder::Grid g;
  g.mirror_diagonals = true;
  g.pole0 = evaluate(w.front(), c);
  g.pole1 = evaluate(w.back(), c);
  for (int r = 0; r < kRings; ++r) {
    std::vector<dvec3> ring;
    for (int col = 0; col < kCols; ++col) ring.push_back(evaluate(w[1 + r * kCols + col], c));
    g.rings.push_back(std::move(ring));
  }
  VertexInfo vi;
  vi.part = Part::Tongue;
  impl.part_vertices[static_cast<std::size_t>(Part::Tongue)] =
      b.add_closed_grid(g, [](int, int) { return Material::Tongue; }, [vi](int, int) { return vi; });
}

std::vector<std::vector<FieldEntry>> tongue_fields(const Head::Impl& impl) {
  const Range vr = impl.part_vertices[static_cast<std::size_t>(Part::Tongue)];
  const Range tr = impl.part_triangles[static_cast<std::size_t>(Part::Tongue)];
  const std::vector<Weights> w = grid_weights();
  if (w.size() != vr.size()) throw std::logic_error("tongue_fields: the tongue part is not the B-spline grid");
  // Volume gradient g_i at the sculpt.
  const auto& pos = impl.base.positions_mm;
  std::vector<dvec3> grad(vr.size(), dvec3(0.0));
  for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
    const std::uint32_t* idx = &impl.base.indices[3 * t];
    for (int k = 0; k < 3; ++k) {
      const dvec3 pb(pos[idx[(k + 1) % 3]]), pc(pos[idx[(k + 2) % 3]]);
      grad[idx[k] - vr.begin] += glm::cross(pb, pc) / 6.0;
    }
  }
  auto volume_rate = [&](const Controls& d) {
    double dv = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) dv += glm::dot(evaluate(w[i], d), grad[i]);
    return dv;
  };
  const auto motions = parameter_motions(neutral_controls(impl.anatomy));
  std::vector<std::vector<FieldEntry>> out(vr.size());
  for (std::size_t p = 0; p < kTongueParams; ++p) {
    const Motion& m = motions[p];
    const double comp_rate = volume_rate(m.compensation);
    if (std::abs(comp_rate) < 1e-6) throw std::logic_error("tongue_fields: a compensation that does not change the volume");
    const double amount = -volume_rate(m.primary) / comp_rate;
    Controls d;
    for (int k = 0; k < kControls; ++k) d[k] = m.primary[k] + amount * m.compensation[k];
    const auto param = static_cast<std::uint8_t>(static_cast<std::size_t>(Param::TongueTipHeight) + p);
    for (std::size_t i = 0; i < w.size(); ++i) {
      const dvec3 vec = evaluate(w[i], d);
      if (glm::dot(vec, vec) > 0.0) out[i].push_back({param, glm::vec3(vec)});
    }
  }
  return out;
}

double tongue_volume_mm3(const Head& head, const HeadMesh& mesh) {
  const Head::Impl& im = head.impl();
  const Range tr = im.part_triangles[static_cast<std::size_t>(Part::Tongue)];
  if (mesh.indices.size() != im.base.indices.size() || mesh.positions_mm.size() != im.base.positions_mm.size())
    throw std::invalid_argument("tongue_volume_mm3: the mesh is not this head's");
  // Divergence theorem: V = 1/6 sum over the closed surface's triangles of a . (b x c).
  double v = 0.0;
  for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
    const std::uint32_t* idx = &mesh.indices[3 * t];
    const dvec3 a(mesh.positions_mm[idx[0]]), b(mesh.positions_mm[idx[1]]), c(mesh.positions_mm[idx[2]]);
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

}  // namespace vl::head
