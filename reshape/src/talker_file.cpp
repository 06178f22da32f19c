// Talker files (talker_file.hpp; docs/formats.md "Talker files").
#include "visemelab/reshape/talker_file.hpp"

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"

namespace vl::reshape {
namespace {

using json = nlohmann::ordered_json;

/// The shortest text that reads back as the same float (positions are single precision).
std::string float_text(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec_text(const glm::dvec3& p) { return "[" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) + "]"; }

std::string hash_or_empty(const std::string& path) {
  if (path.empty() || !std::filesystem::is_regular_file(path)) return "";
  return sha256_file(path);
}

}  // namespace

TalkerFile talker_from(const ReshapeResult& result, const head::Head& canonical, const ReshapeSources& sources,
                       std::size_t target_triangles) {
  TalkerFile t;
  t.shape.positions_mm = result.positions_mm;
  t.shape.topology_sha256 = canonical.topology_sha256();
  t.triangle_count = canonical.rest().triangle_count();
  t.landmarks = result.landmarks;
  t.target_mesh = sources.target;
  t.target_mesh_sha256 = hash_or_empty(sources.target);
  t.target_landmarks = sources.landmarks;
  t.target_landmarks_sha256 = hash_or_empty(sources.landmarks);
  t.target_triangles = target_triangles;
  t.fit = result;
  t.fit.positions_mm.clear();
  t.software_version = software_version();
  return t;
}

std::string talker_json(const TalkerFile& t) {
  // Written by hand around the long position array: one line per vertex keeps the file
  // readable and diffable.
  const ReshapeResult& f = t.fit;
  std::string s = std::string("{\n  \"format\": \"") + kTalkerFormat + "\",\n";
  s += "  \"software_version\": " + json(t.software_version).dump() + ",\n";
  s += "  \"canonical\": {\"vertices\": " + std::to_string(t.shape.positions_mm.size()) + ", \"triangles\": " +
       std::to_string(t.triangle_count) + ", \"topology_sha256\": " + json(t.shape.topology_sha256).dump() + "},\n";
  s += "  \"target\": {\"mesh\": " + json(t.target_mesh).dump() + ", \"mesh_sha256\": " + json(t.target_mesh_sha256).dump() +
       ", \"triangles\": " + std::to_string(t.target_triangles) + ", \"landmarks\": " + json(t.target_landmarks).dump() +
       ", \"landmarks_sha256\": " + json(t.target_landmarks_sha256).dump() + "},\n";
  const glm::dmat3& R = f.target_to_head.rotation;
  s += "  \"target_to_head\": {\"rotation\": [";
  for (int r = 0; r < 3; ++r) s += std::string(r ? ", " : "") + vec_text(glm::dvec3(R[0][r], R[1][r], R[2][r]));
  s += "], \"translation_mm\": " + vec_text(f.target_to_head.translation) + "},\n";
  s += "  \"size_ratio\": " + format_number(f.size_ratio) + ",\n";
  s += "  \"fit\": {\"similarity_rms_mm\": " + format_number(f.similarity_rms_mm) + ", \"landmark_max_error_mm\": " +
       format_number(f.landmark_max_error_mm) + ", \"face_vertices\": " + std::to_string(f.face_vertices) + ", \"projected\": " +
       std::to_string(f.projected) + ", \"folded\": " + std::to_string(f.folded) + ", \"missed\": " + std::to_string(f.missed) +
       ", \"flipped_triangles\": " + std::to_string(f.flipped_triangles) + ", \"degenerate_triangles\": " +
       std::to_string(f.degenerate_triangles) + ",\n    \"not_star_shaped\": [";
  for (std::size_t k = 0; k < f.not_star_shaped.size(); ++k) {
    const RegionReport& r = f.not_star_shaped[k];
    s += std::string(k ? ", " : "") + "{\"landmark\": " + json(r.landmark).dump() + ", \"face_vertices\": " + std::to_string(r.face_vertices) +
         ", \"folded\": " + std::to_string(r.folded) + ", \"missed\": " + std::to_string(r.missed) + "}";
  }
  s += "]},\n  \"target_landmarks\": {";
  for (std::size_t k = 0; k < f.target_landmarks.size(); ++k)
    s += std::string(k ? ", " : "") + json(f.target_landmarks[k].name).dump() + ": " + vec_text(f.target_landmarks[k].position);
  s += "},\n  \"landmarks\": {";
  for (std::size_t k = 0; k < t.landmarks.size(); ++k)
    s += std::string(k ? ", " : "") + json(t.landmarks[k].name).dump() + ": " + vec_text(t.landmarks[k].position);
  s += "},\n  \"positions_mm\": [\n";
  for (std::size_t i = 0; i < t.shape.positions_mm.size(); ++i) {
    const glm::vec3 p = t.shape.positions_mm[i];
    s += "    " + float_text(p.x) + ", " + float_text(p.y) + ", " + float_text(p.z) + (i + 1 < t.shape.positions_mm.size() ? ",\n" : "\n");
  }
  return s + "  ]\n}\n";
}

void write_talker(const std::filesystem::path& path, const TalkerFile& talker) { write_file_atomically(path, talker_json(talker)); }

TalkerFile read_talker(const std::filesystem::path& path) {
  const std::string src = path.string();
  const std::string text = read_file(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(src, std::string("not valid JSON: ") + e.what());
  }
  auto member = [&](const json& obj, const char* key, const std::string& at) -> const json& {
    if (!obj.is_object()) throw InputError(src, at + ": must be an object");
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(src, (at.empty() ? std::string() : at + ".") + key + ": missing");
    return *it;
  };
  const json& fmt = member(j, "format", "");
  if (!fmt.is_string() || fmt.get<std::string>() != kTalkerFormat)
    throw InputError(src, std::string("format: expected \"") + kTalkerFormat + "\", found " + fmt.dump());
  TalkerFile t;
  const json& canon = member(j, "canonical", "");
  const json& nv = member(canon, "vertices", "canonical");
  const json& topo = member(canon, "topology_sha256", "canonical");
  if (!nv.is_number_unsigned()) throw InputError(src, "canonical.vertices: must be a count");
  if (!topo.is_string()) throw InputError(src, "canonical.topology_sha256: must be a string");
  const std::size_t n = nv.get<std::size_t>();
  t.shape.topology_sha256 = topo.get<std::string>();
  if (const auto tr = canon.find("triangles"); tr != canon.end() && tr->is_number_unsigned()) t.triangle_count = tr->get<std::size_t>();
  const json& pos = member(j, "positions_mm", "");
  if (!pos.is_array() || pos.size() != 3 * n)
    throw InputError(src, "positions_mm: must hold 3 numbers per vertex (" + std::to_string(3 * n) + " for canonical.vertices " +
                              std::to_string(n) + "), found " + (pos.is_array() ? std::to_string(pos.size()) : std::string("no array")));
  t.shape.positions_mm.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const json& v = pos[3 * i + static_cast<std::size_t>(c)];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw InputError(src, "positions_mm[" + std::to_string(3 * i + static_cast<std::size_t>(c)) + "] (vertex " + std::to_string(i) +
                                  "): not a finite number");
      t.shape.positions_mm[i][c] = v.get<float>();
    }
  const json& lm = member(j, "landmarks", "");
  if (!lm.is_object()) throw InputError(src, "landmarks: must be an object of name: [x, y, z]");
  for (auto it = lm.begin(); it != lm.end(); ++it) {
    const json& v = it.value();
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw InputError(src, "landmarks." + it.key() + ": must be [x, y, z]");
    t.landmarks.push_back({it.key(), glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>())});
  }
  // How it was made: informative, but a mistyped value is still named.
  try {
    if (const auto tg = j.find("target"); tg != j.end() && tg->is_object()) {
      t.target_mesh = tg->value("mesh", "");
      t.target_mesh_sha256 = tg->value("mesh_sha256", "");
      t.target_landmarks = tg->value("landmarks", "");
      t.target_landmarks_sha256 = tg->value("landmarks_sha256", "");
      t.target_triangles = tg->value("triangles", std::size_t{0});
    }
    if (const auto fit = j.find("size_ratio"); fit != j.end() && fit->is_number()) t.fit.size_ratio = fit->get<double>();
    t.software_version = j.value("software_version", "");
  } catch (const json::exception& e) {
    throw InputError(src, std::string("target or software_version: mistyped field: ") + e.what());
  }
  t.shape.source = src;
  t.shape.sha256 = sha256_hex(text);
  return t;
}

std::shared_ptr<const head::HeadShape> load_head_shape(const std::filesystem::path& path) {
  return std::make_shared<const head::HeadShape>(read_talker(path).shape);
}

}  // namespace vl::reshape
