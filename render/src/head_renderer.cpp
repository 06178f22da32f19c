#include "visemelab/render/head_renderer.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gl_functions.hpp"

namespace vl::render {
namespace {

// Section caps in the cutaway. Every part of the head is a closed, outward-oriented surface
// (the skin is the whole head's flesh with the mouth as a pocket), so where the clip plane cuts
// a part, the first surface the eye meets through the cut is that part's own inside: its back
// faces. Drawing back faces flat in the part's section colour (section_colour_srgb) therefore
// fills exactly the cut face, the same picture the stencil capping technique gives (back faces
// flip a stencil bit per part with the clip on, then a quad in the plane is drawn where the bit
// is set), in the one pass the frame already costs: no stencil buffer, no extra draw, and
// nothing changes without the clip plane. Where parts are nested (teeth in the gums, the
// palate's top in the flesh) the innermost part's section shows, as it should. The difference
// from stencil caps: a point of the plane inside one part and behind it another part's front
// face (a part reaching beyond the one cut, in the same half) shows that front face lit. Here
// that is how the airway reads as a tube: in the head's flesh (the skin solid) between the
// velum and the pharyngeal wall the eye meets the wall's lateral part lit, where a stencil cap
// of the skin would paint the airway as flesh.
//
// Lighting (both shaders): Blinn-Phong with a key and a fill light in linear space, sRGB out;
// interior materials are scaled by an occlusion factor falling with depth behind the lips.
// Material properties are looked up per vertex and interpolated, so a triangle spanning two
// materials (the head assigns materials per vertex) blends across instead of showing the
// provoking vertex's colour as a saw-tooth edge.
//
// Where it is evaluated is Appearance::lighting: per vertex (Gouraud; the default) or per
// fragment. On llvmpipe the fragment shader runs for every MSAA sample, so per-fragment lighting
// costs about twice the whole frame at 4x; the head is dense enough (about one vertex per
// 2x2 pixels of face at 640x480) that per-vertex lighting looks the same but for slightly
// softer highlights.
constexpr const char* kLighting = R"(
uniform vec3 u_eye_mm;
uniform vec3 u_key_dir;
uniform vec3 u_key_colour;
uniform vec3 u_fill_dir;
uniform vec3 u_fill_colour;
uniform vec3 u_ambient;
uniform vec3 u_mouth_mm;
uniform float u_interior_depth_mm;
uniform float u_occlusion;  // 1: interior darkens with depth behind the lips; 0: cutaway, lit as seen

vec3 shade(vec3 n, vec3 v, vec3 l, vec3 colour, vec3 albedo, float ks, float shininess) {
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float spec = diffuse > 0.0 ? ks * pow(max(dot(n, h), 0.0), shininess) : 0.0;
  return colour * (albedo * diffuse + vec3(spec));
}

// surface = (specular, shininess, interior); returns sRGB.
vec3 lit(vec3 position_mm, vec3 n, vec3 albedo, vec3 surface, bool front_facing) {
  vec3 v = normalize(u_eye_mm - position_mm);
  if (!front_facing) n = -n;
  vec3 c = albedo * u_ambient
         + shade(n, v, u_key_dir, u_key_colour, albedo, surface.x, surface.y)
         + shade(n, v, u_fill_dir, u_fill_colour, albedo, surface.x, surface.y);
  float depth = max(u_mouth_mm.z - position_mm.z, 0.0);
  c *= mix(1.0, clamp(1.0 - 0.85 * depth / u_interior_depth_mm, 0.15, 1.0), surface.z * u_occlusion);
  return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
}
)";

constexpr const char* kVertexShader = R"(
const int kMaterials = VL_MATERIALS;     // head::Material::Count, defined by compile()
layout(location = 0) in vec3 a_position_mm;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_material;
layout(location = 3) in float a_highlight;  // 0..1: mix of the highlight colour (tongue contact)
uniform vec3 u_highlight;               // linear
uniform float u_highlight_on;           // 1 in styled draws; the plain draw ignores the weights
uniform mat4 u_view_projection;
uniform vec4 u_clip_plane;              // keeps dot(plane, (p, 1)) >= 0 while GL_CLIP_DISTANCE0 is on
uniform vec3 u_albedo[kMaterials];      // linear
uniform float u_specular[kMaterials];
uniform float u_shininess[kMaterials];
uniform float u_interior[kMaterials];   // 1 for teeth, tongue, cavity, gums
uniform vec3 u_section_srgb[kMaterials];  // flat colour of the cut faces (section caps)
uniform float u_section;                // 1: cutaway, inward faces are the section caps
uniform float u_cap_at_plane[kMaterials];  // 1: this material's cap is drawn at the cut plane (the tongue)
#ifdef VL_SECTION
out vec3 v_world_mm;
out float v_cap_at_plane;
#endif
out float v_highlight;
#ifdef VL_PER_VERTEX
out vec3 v_front;                       // lit colour seen from the outward side
out vec3 v_back;                        // ... and from the inward side (cavity, lip insides), or the cap
#else
out vec3 v_position_mm;
out vec3 v_normal;
out vec3 v_albedo;
out vec3 v_surface;
out vec3 v_section;
#endif
void main() {
  int m = min(int(a_material), kMaterials - 1);
  vec3 surface = vec3(u_specular[m], u_shininess[m], u_interior[m]);
  v_highlight = a_highlight * u_highlight_on;
  vec3 albedo = mix(u_albedo[m], u_highlight, v_highlight);
#ifdef VL_PER_VERTEX
  vec3 n = normalize(a_normal);
  v_front = lit(a_position_mm, n, albedo, surface, true);
  v_back = u_section > 0.5 ? u_section_srgb[m] : lit(a_position_mm, n, albedo, surface, false);
#else
  v_position_mm = a_position_mm;
  v_normal = a_normal;
  v_albedo = albedo;
  v_surface = surface;
  v_section = u_section_srgb[m];
#endif
#ifdef VL_SECTION
  v_world_mm = a_position_mm;
  v_cap_at_plane = u_cap_at_plane[m];
#endif
  gl_Position = u_view_projection * vec4(a_position_mm, 1.0);
  gl_ClipDistance[0] = dot(u_clip_plane, vec4(a_position_mm, 1.0));
}
)";

constexpr const char* kFragmentShader = R"(
#ifdef VL_PER_VERTEX
in vec3 v_front;
in vec3 v_back;
#else
in vec3 v_position_mm;
in vec3 v_normal;
in vec3 v_albedo;
in vec3 v_surface;
in vec3 v_section;
uniform float u_section;
#endif
#ifdef VL_SECTION
in vec3 v_world_mm;
in float v_cap_at_plane;
uniform vec4 u_clip_plane;
uniform mat4 u_view_projection;
#ifdef VL_PER_VERTEX
uniform vec3 u_eye_mm;
#endif
#endif
uniform float u_alpha;                  // < 1: a see-through part (DrawStyle), blended
in float v_highlight;
uniform float u_highlight_pass;         // 1: only the highlighted surface, flat, over everything drawn
uniform vec3 u_highlight_srgb;
out vec4 o_colour;
void main() {
  if (u_highlight_pass > 0.5 && v_highlight < 0.5) discard;
#ifdef VL_PER_VERTEX
  o_colour = vec4(gl_FrontFacing ? v_front : v_back, u_alpha);
#else
  if (!gl_FrontFacing && u_section > 0.5) o_colour = vec4(v_section, u_alpha);
  else o_colour = vec4(lit(v_position_mm, normalize(v_normal), v_albedo, v_surface, gl_FrontFacing), u_alpha);
#endif
  if (u_highlight_pass > 0.5) o_colour = vec4(u_highlight_srgb, 1.0);
#ifdef VL_SECTION
  // In the section, the highlight that belongs to the cut: a cap is the inside of the part's far
  // half (see the top of this file), so a cap pixel's highlight comes from wherever that surface
  // is. Only a cap point within 8 mm of the plane shows it: near the top of the tongue's dome
  // that is the contact on the plane itself, a band under the roof's section about 1 mm deep,
  // while the lateral contact of /t d n/ (12 mm and more from the midline) would otherwise paint
  // the whole section.
  if (u_highlight_pass > 0.5 && abs(dot(u_clip_plane, vec4(v_world_mm, 1.0))) > 8.0) discard;
  // The tongue's cap at the depth of the cut plane, where the eye's ray through this back face
  // crosses it, plus a thousandth of the way to the back face (nested caps keep their order):
  // so a surface inside the tongue (the mouth pocket's wall where the raised tongue passes
  // through it) cannot show through the section.
  gl_FragDepth = gl_FragCoord.z;
  if (!gl_FrontFacing && v_cap_at_plane > 0.5) {
    vec3 d = v_world_mm - u_eye_mm;
    float across = dot(u_clip_plane.xyz, d);
    if (across != 0.0) {
      float t = clamp(-(dot(u_clip_plane.xyz, u_eye_mm) + u_clip_plane.w) / across, 0.0, 1.0);
      vec4 q = u_view_projection * vec4(u_eye_mm + t * d, 1.0);
      float plane_depth = clamp(0.5 * q.z / q.w + 0.5, 0.0, 1.0);
      gl_FragDepth = plane_depth + 0.001 * (gl_FragCoord.z - plane_depth);
    }
  }
#endif
}
)";

// Marks (DrawStyle::marks): round dots of a fixed size in pixels, drawn as points over the
// picture without the depth test, a fill and a rim.
constexpr const char* kMarkVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position_mm;
layout(location = 1) in vec3 a_fill;
layout(location = 2) in vec3 a_outline;
layout(location = 3) in float a_diameter_px;
uniform mat4 u_view_projection;
out vec3 v_fill;
out vec3 v_outline;
void main() {
  v_fill = a_fill;
  v_outline = a_outline;
  gl_PointSize = a_diameter_px;
  gl_Position = u_view_projection * vec4(a_position_mm, 1.0);
}
)";
constexpr const char* kMarkFragmentShader = R"(#version 330 core
in vec3 v_fill;
in vec3 v_outline;
out vec4 o_colour;
void main() {
  float r = 2.0 * length(gl_PointCoord - vec2(0.5));
  if (r > 1.0) discard;
  o_colour = vec4(r > 0.6 ? v_outline : v_fill, 1.0);
}
)";

GLuint compile_source(GLenum type, GLsizei count, const char* const* sources) {
  const GLuint shader = gl::CreateShader(type);
  gl::ShaderSource(shader, count, sources, nullptr);
  gl::CompileShader(shader);
  GLint ok = 0;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl::GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl::DeleteShader(shader);
    throw std::runtime_error(std::string("head shader does not compile: ") + log);
  }
  return shader;
}

GLuint compile(GLenum type, const char* body, bool per_vertex, bool section) {
  const std::string materials = "#define VL_MATERIALS " + std::to_string(kMaterialCount) + "\n";
  const char* sources[] = {"#version 330 core\n", materials.c_str(), per_vertex ? "#define VL_PER_VERTEX\n" : "",
                           section ? "#define VL_SECTION\n" : "", type == GL_VERTEX_SHADER || !per_vertex ? kLighting : "", body};
  return compile_source(type, 6, sources);
}

/// section: the cutaway's variant, which writes the tongue cap's depth (a shader writing
/// gl_FragDepth loses early depth testing, so the front view keeps the plain one).
GLuint link(GLuint vs, GLuint fs) {
  const GLuint program = gl::CreateProgram();
  gl::AttachShader(program, vs);
  gl::AttachShader(program, fs);
  gl::LinkProgram(program);
  gl::DeleteShader(vs);
  gl::DeleteShader(fs);
  GLint ok = 0;
  gl::GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl::GetProgramInfoLog(program, sizeof log, nullptr, log);
    gl::DeleteProgram(program);
    throw std::runtime_error(std::string("head shader does not link: ") + log);
  }
  return program;
}

GLuint link_program(bool per_vertex, bool section) {
  return link(compile(GL_VERTEX_SHADER, kVertexShader, per_vertex, section),
              compile(GL_FRAGMENT_SHADER, kFragmentShader, per_vertex, section));
}

GLuint link_mark_program() {
  return link(compile_source(GL_VERTEX_SHADER, 1, &kMarkVertexShader),
              compile_source(GL_FRAGMENT_SHADER, 1, &kMarkFragmentShader));
}

glm::vec3 srgb_to_linear(const glm::vec3& c) {
  return {std::pow(c.r, 2.2f), std::pow(c.g, 2.2f), std::pow(c.b, 2.2f)};
}

void check_mesh(const head::HeadMesh& mesh) {
  if (mesh.positions_mm.empty() || mesh.normals.size() != mesh.positions_mm.size() ||
      mesh.materials.size() != mesh.positions_mm.size() || mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument("HeadRenderer: positions, normals and materials must have one entry per vertex");
  }
}

bool is_interior(head::Material m) {
  return m == head::Material::Teeth || m == head::Material::Tongue || m == head::Material::Cavity ||
         m == head::Material::Gums || m == head::Material::Palate;
}

}  // namespace

HeadRenderer::HeadRenderer(const head::HeadMesh& mesh, const Appearance& appearance) : appearance_(appearance) {
  check_mesh(mesh);
  vertex_count_ = mesh.positions_mm.size();
  index_count_ = mesh.indices.size();
  for (std::uint32_t i : mesh.indices) {
    if (i >= vertex_count_) throw std::invalid_argument("HeadRenderer: index out of range");
  }
  program_ = link_program(appearance_.lighting == Lighting::PerVertex, false);
  section_program_ = link_program(appearance_.lighting == Lighting::PerVertex, true);
  gl::GenVertexArrays(1, &vao_);
  gl::BindVertexArray(vao_);
  const auto vec3_bytes = static_cast<GLsizeiptr>(vertex_count_ * sizeof(glm::vec3));
  gl::GenBuffers(1, &position_vbo_);
  gl::BindBuffer(GL_ARRAY_BUFFER, position_vbo_);
  gl::BufferData(GL_ARRAY_BUFFER, vec3_bytes, mesh.positions_mm.data(), GL_STREAM_DRAW);
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  gl::EnableVertexAttribArray(0);
  gl::GenBuffers(1, &normal_vbo_);
  gl::BindBuffer(GL_ARRAY_BUFFER, normal_vbo_);
  gl::BufferData(GL_ARRAY_BUFFER, vec3_bytes, mesh.normals.data(), GL_STREAM_DRAW);
  gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  gl::EnableVertexAttribArray(1);
  static_assert(sizeof(head::Material) == 1, "materials are uploaded as bytes");
  gl::GenBuffers(1, &material_vbo_);
  gl::BindBuffer(GL_ARRAY_BUFFER, material_vbo_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_count_), mesh.materials.data(), GL_STATIC_DRAW);
  gl::VertexAttribIPointer(2, 1, GL_UNSIGNED_BYTE, 1, nullptr);
  gl::EnableVertexAttribArray(2);
  const std::vector<float> no_highlight(vertex_count_, 0.0f);
  gl::GenBuffers(1, &highlight_vbo_);
  gl::BindBuffer(GL_ARRAY_BUFFER, highlight_vbo_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_count_ * sizeof(float)), no_highlight.data(), GL_STREAM_DRAW);
  gl::VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
  gl::EnableVertexAttribArray(3);
  // The styled draws' copy of the triangles grouped by material; the plain draw keeps the
  // mesh's own order (its pictures stay bit-identical).
  std::vector<std::vector<std::uint32_t>> groups(kMaterialCount);
  for (std::size_t t = 0; t < index_count_; t += 3) {
    auto& group = groups[static_cast<std::size_t>(mesh.materials[mesh.indices[t]])];
    group.insert(group.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(t),
                 mesh.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  std::vector<std::uint32_t> grouped;
  grouped.reserve(index_count_);
  material_first_.push_back(0);
  for (const auto& group : groups) {
    grouped.insert(grouped.end(), group.begin(), group.end());
    material_first_.push_back(grouped.size());
  }
  gl::GenBuffers(1, &material_ebo_);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, material_ebo_);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_count_ * sizeof(std::uint32_t)),
                 grouped.data(), GL_STATIC_DRAW);
  gl::GenBuffers(1, &ebo_);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_count_ * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
  gl::BindVertexArray(0);

  mark_program_ = link_mark_program();
  gl::GenVertexArrays(1, &mark_vao_);
  gl::BindVertexArray(mark_vao_);
  gl::GenBuffers(1, &mark_vbo_);
  gl::BindBuffer(GL_ARRAY_BUFFER, mark_vbo_);
  const auto stride = static_cast<GLsizei>(sizeof(PointMark));
  static_assert(sizeof(PointMark) == 10 * sizeof(float), "a mark is uploaded as 10 floats");
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(PointMark, position_mm)));
  gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(PointMark, fill_srgb)));
  gl::VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(PointMark, outline_srgb)));
  gl::VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(PointMark, diameter_px)));
  for (GLuint a = 0; a < 4; ++a) gl::EnableVertexAttribArray(a);
  gl::BindVertexArray(0);

  // Material constants never change: set them once, in both programs.
  std::vector<glm::vec3> albedo;
  std::vector<glm::vec3> section;
  std::vector<float> specular, shininess, interior;
  for (std::size_t k = 0; k < kMaterialCount; ++k) {
    const auto& m = appearance_.materials[k];
    section.push_back(section_colour_srgb(appearance_, static_cast<head::Material>(k)));
    albedo.push_back(srgb_to_linear(m.colour_srgb));
    specular.push_back(m.specular);
    shininess.push_back(m.shininess);
    interior.push_back(is_interior(static_cast<head::Material>(k)) ? 1.0f : 0.0f);
  }
  std::vector<float> cap_at_plane(kMaterialCount, 0.0f);
  cap_at_plane[static_cast<std::size_t>(head::Material::Tongue)] = 1.0f;
  const auto n = static_cast<GLsizei>(kMaterialCount);
  for (const GLuint program : {program_, section_program_}) {
    gl::UseProgram(program);
    gl::Uniform3fv(gl::GetUniformLocation(program, "u_albedo"), n, glm::value_ptr(albedo[0]));
    gl::Uniform1fv(gl::GetUniformLocation(program, "u_specular"), n, specular.data());
    gl::Uniform1fv(gl::GetUniformLocation(program, "u_shininess"), n, shininess.data());
    gl::Uniform1fv(gl::GetUniformLocation(program, "u_interior"), n, interior.data());
    gl::Uniform3fv(gl::GetUniformLocation(program, "u_section_srgb"), n, glm::value_ptr(section[0]));
    gl::Uniform3fv(gl::GetUniformLocation(program, "u_ambient"), 1, glm::value_ptr(appearance_.ambient));
    gl::Uniform1f(gl::GetUniformLocation(program, "u_interior_depth_mm"), appearance_.interior_depth_mm);
    gl::Uniform1fv(gl::GetUniformLocation(program, "u_cap_at_plane"), n, cap_at_plane.data());
    gl::Uniform1f(gl::GetUniformLocation(program, "u_alpha"), 1.0f);
    gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_on"), 0.0f);
    gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_pass"), 0.0f);
  }
  gl::UseProgram(0);
  gl::check_error("HeadRenderer setup");
}

HeadRenderer::~HeadRenderer() {
  const GLuint buffers[] = {position_vbo_, normal_vbo_, material_vbo_, ebo_, highlight_vbo_, material_ebo_, mark_vbo_};
  gl::DeleteBuffers(7, buffers);
  gl::DeleteVertexArrays(1, &vao_);
  gl::DeleteVertexArrays(1, &mark_vao_);
  gl::DeleteProgram(program_);
  gl::DeleteProgram(section_program_);
  gl::DeleteProgram(mark_program_);
}

void HeadRenderer::update(const head::HeadMesh& mesh) {
  check_mesh(mesh);
  if (mesh.positions_mm.size() != vertex_count_ || mesh.indices.size() != index_count_) {
    throw std::invalid_argument("HeadRenderer::update: mesh topology differs from the constructor's");
  }
  const auto bytes = static_cast<GLsizeiptr>(vertex_count_ * sizeof(glm::vec3));
  gl::BindBuffer(GL_ARRAY_BUFFER, position_vbo_);
  gl::BufferSubData(GL_ARRAY_BUFFER, 0, bytes, mesh.positions_mm.data());
  gl::BindBuffer(GL_ARRAY_BUFFER, normal_vbo_);
  gl::BufferSubData(GL_ARRAY_BUFFER, 0, bytes, mesh.normals.data());
  gl::BindBuffer(GL_ARRAY_BUFFER, 0);
}

void HeadRenderer::set_highlight(std::span<const float> weights) {
  if (!weights.empty() && weights.size() != vertex_count_) {
    throw std::invalid_argument("HeadRenderer::set_highlight: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(vertex_count_) + " vertices");
  }
  if (weights.empty() && !highlighted_) return;
  const std::vector<float> zeros(weights.empty() ? vertex_count_ : 0, 0.0f);
  const float* data = weights.empty() ? zeros.data() : weights.data();
  gl::BindBuffer(GL_ARRAY_BUFFER, highlight_vbo_);
  gl::BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertex_count_ * sizeof(float)), data);
  gl::BindBuffer(GL_ARRAY_BUFFER, 0);
  highlighted_ = !weights.empty();
}

void HeadRenderer::draw(const Camera& camera, int width_px, int height_px) const {
  const bool cut = camera.clip_plane_mm.has_value();
  const GLuint program = cut ? section_program_ : program_;
  begin_draw(camera, width_px, height_px, program);
  gl::BindVertexArray(vao_);
  gl::DrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  gl::BindVertexArray(0);
  gl::UseProgram(0);
}

void HeadRenderer::draw(const Camera& camera, int width_px, int height_px, const DrawStyle& style) const {
  style.validate();
  const bool cut = camera.clip_plane_mm.has_value();
  const GLuint program = cut ? section_program_ : program_;
  begin_draw(camera, width_px, height_px, program);
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_highlight"), 1, glm::value_ptr(srgb_to_linear(style.highlight_srgb)));
  gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_on"), 1.0f);
  const GLint alpha = gl::GetUniformLocation(program, "u_alpha");
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, material_ebo_);
  const auto draw_group = [&](std::size_t m) {
    const std::size_t first = material_first_[m], count = material_first_[m + 1] - first;
    if (count == 0) return;
    gl::DrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
  };
  gl::Uniform1f(alpha, 1.0f);
  for (std::size_t m = 0; m < kMaterialCount; ++m)
    if (style.opacity[m] >= 1.0f) draw_group(m);
  // See-through parts: blended over the opaque picture in one unsorted pass, their front faces
  // only (every part is a closed outward-facing surface, so the back faces are its far side and
  // would double its opacity) and without writing depth, so a part behind another still shows.
  gl::Enable(GL_BLEND);
  gl::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl::DepthMask(GL_FALSE);
  gl::Enable(GL_CULL_FACE);
  gl::CullFace(GL_BACK);
  for (std::size_t m = 0; m < kMaterialCount; ++m) {
    if (style.opacity[m] <= 0.0f || style.opacity[m] >= 1.0f) continue;
    gl::Uniform1f(alpha, style.opacity[m]);
    draw_group(m);
  }
  gl::Disable(GL_CULL_FACE);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::Uniform1f(alpha, 1.0f);
  // The highlight (tongue-palate contact) over whatever see-through part covers it: the opaque
  // parts again, only where their highlight weight is at least one half, flat in the highlight
  // colour. The see-through pass wrote no depth, so the depth buffer still holds the opaque
  // surfaces and LEQUAL lets exactly their visible fragments through.
  if (highlighted_) {
    gl::DepthFunc(GL_LEQUAL);
    gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_pass"), 1.0f);
    gl::Uniform3fv(gl::GetUniformLocation(program, "u_highlight_srgb"), 1, glm::value_ptr(style.highlight_srgb));
    for (std::size_t m = 0; m < kMaterialCount; ++m)
      if (style.opacity[m] >= 1.0f) draw_group(m);
    gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_pass"), 0.0f);
    gl::DepthFunc(GL_LESS);
  }
  gl::Uniform1f(gl::GetUniformLocation(program, "u_highlight_on"), 0.0f);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);  // the VAO's own again, for the plain draw
  gl::BindVertexArray(0);
  gl::UseProgram(0);
  draw_marks(camera, style.marks);
}

void HeadRenderer::draw_marks(const Camera& camera, const std::vector<PointMark>& marks) const {
  if (marks.empty()) return;
  gl::UseProgram(mark_program_);
  const glm::mat4 view_projection = camera.projection * camera.view;
  gl::UniformMatrix4fv(gl::GetUniformLocation(mark_program_, "u_view_projection"), 1, GL_FALSE,
                       glm::value_ptr(view_projection));
  gl::BindVertexArray(mark_vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, mark_vbo_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(marks.size() * sizeof(PointMark)), marks.data(), GL_STREAM_DRAW);
  gl::Disable(GL_DEPTH_TEST);
  gl::Disable(GL_CLIP_DISTANCE0);
  gl::Enable(GL_PROGRAM_POINT_SIZE);
  gl::DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(marks.size()));  // colours are sRGB in and out
  gl::Disable(GL_PROGRAM_POINT_SIZE);
  gl::Enable(GL_DEPTH_TEST);
  gl::BindBuffer(GL_ARRAY_BUFFER, 0);
  gl::BindVertexArray(0);
  gl::UseProgram(0);
}

void HeadRenderer::begin_draw(const Camera& camera, int width_px, int height_px, std::uint32_t program) const {
  const glm::vec3 bg = appearance_.background_srgb;
  gl::Viewport(0, 0, width_px, height_px);
  gl::ClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::Disable(GL_CULL_FACE);  // the cavity and the insides of the lips are seen from within
  gl::Enable(GL_MULTISAMPLE);

  const bool cut = camera.clip_plane_mm.has_value();
  gl::UseProgram(program);
  const glm::mat4 view_projection = camera.projection * camera.view;
  gl::UniformMatrix4fv(gl::GetUniformLocation(program, "u_view_projection"), 1, GL_FALSE,
                       glm::value_ptr(view_projection));
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_eye_mm"), 1, glm::value_ptr(camera.position_mm));
  // Lights are fixed to the camera: turn their camera-space directions into head space.
  const auto to_world = [&](const glm::vec3& d) {
    return glm::normalize(d.x * camera.right + d.y * camera.up - d.z * camera.forward);
  };
  const glm::vec3 key = to_world(appearance_.key.direction_camera);
  const glm::vec3 fill = to_world(appearance_.fill.direction_camera);
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_key_dir"), 1, glm::value_ptr(key));
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_key_colour"), 1, glm::value_ptr(appearance_.key.colour));
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_fill_dir"), 1, glm::value_ptr(fill));
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_fill_colour"), 1, glm::value_ptr(appearance_.fill.colour));
  gl::Uniform3fv(gl::GetUniformLocation(program, "u_mouth_mm"), 1, glm::value_ptr(mouth_mm_));
  // Cutaway: the clip plane removes the near half; the inside is lit as it is seen, not darkened.
  if (cut) gl::Enable(GL_CLIP_DISTANCE0); else gl::Disable(GL_CLIP_DISTANCE0);
  const glm::vec4 plane = cut ? *camera.clip_plane_mm : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  gl::Uniform4fv(gl::GetUniformLocation(program, "u_clip_plane"), 1, glm::value_ptr(plane));
  gl::Uniform1f(gl::GetUniformLocation(program, "u_occlusion"), cut ? 0.0f : 1.0f);
  gl::Uniform1f(gl::GetUniformLocation(program, "u_section"), cut ? 1.0f : 0.0f);
}

}  // namespace vl::render
