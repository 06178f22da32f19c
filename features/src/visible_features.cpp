// The features folder (docs/formats.md §13): reading with errors that name the file and line
// or key, writing atomically with features.json last.
#include "visemelab/features/visible_features.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl::features {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kJsonName = "features.json";
constexpr const char* kCsvName = "features.csv";
const std::vector<std::string> kKeyColumns = {"talker", "word", "frame", "time_s"};

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// A JSON value of the expected type at `key` of `obj`, or InputError naming the file and key path.
const nlohmann::json& member(const nlohmann::json& obj, const std::string& key, const std::string& path,
                             const std::string& where, nlohmann::json::value_t type) {
  if (!obj.is_object() || !obj.contains(key)) throw InputError(path, where + key + ": missing");
  const nlohmann::json& v = obj[key];
  const bool ok = type == nlohmann::json::value_t::number_float ? v.is_number()
                  : type == nlohmann::json::value_t::number_integer ? v.is_number_integer()
                                                                  : v.type() == type;
  if (!ok) throw InputError(path, where + key + ": has the wrong type (" + std::string(v.type_name()) + ")");
  return v;
}

std::string text_of(const nlohmann::json& obj, const std::string& key, const std::string& path, const std::string& where) {
  return member(obj, key, path, where, nlohmann::json::value_t::string).get<std::string>();
}

MouthRoi roi_of(const nlohmann::json& j, const std::string& path, const std::string& where) {
  if (!j.is_array() || j.size() != 4) throw InputError(path, where + ": must be [x, y, width, height] in pixels");
  for (const auto& v : j)
    if (!v.is_number_integer()) throw InputError(path, where + ": must hold four integers");
  MouthRoi r{j[0].get<int>(), j[1].get<int>(), j[2].get<int>(), j[3].get<int>()};
  if (r.width_px <= 0 || r.height_px <= 0) throw InputError(path, where + ": width and height must be positive");
  return r;
}

}  // namespace

const std::vector<std::string>& geometry_column_names() {
  static const std::vector<std::string> names = {"lip_aperture_mm", "lip_width_mm", "lip_protrusion_mm",
                                                 "lip_area_mm2", "teeth_visible_mm2", "tongue_visible_mm2"};
  return names;
}

const ClipFeatures* VisibleFeatures::find(std::string_view talker_name, std::string_view word) const {
  const std::string w = lower(word);
  for (const auto& c : clips)
    if (c.talker == talker_name && lower(c.word) == w) return &c;
  return nullptr;
}

const TalkerFeatures* VisibleFeatures::talker(std::string_view name) const {
  for (const auto& t : talkers)
    if (t.talker == name) return &t;
  return nullptr;
}

VisibleFeatures VisibleFeatures::load(const fs::path& dir) {
  const fs::path json_path = dir / kJsonName, csv_path = dir / kCsvName;
  const std::string jp = json_path.string();
  if (!fs::exists(json_path))
    throw InputError(jp, "missing: not a features folder written by observe (or an unfinished one)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(json_path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(jp, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"] != kFeaturesFormat)
    throw InputError(jp, std::string("format: expected '") + kFeaturesFormat + "'");
  VisibleFeatures f;
  f.software_version = text_of(j, "software_version", jp, "");
  const auto& app = member(j, "appearance", jp, "", nlohmann::json::value_t::object);
  f.appearance_method = text_of(app, "method", jp, "appearance.");
  for (const auto& n : member(app, "columns", jp, "appearance.", nlohmann::json::value_t::array)) {
    if (!n.is_string()) throw InputError(jp, "appearance.columns: must be strings");
    f.appearance_names.push_back(n.get<std::string>());
  }
  if (f.appearance_names.empty()) throw InputError(jp, "appearance.columns: empty");
  for (const auto& n : member(j, "geometry_columns", jp, "", nlohmann::json::value_t::array)) {
    if (!n.is_string()) throw InputError(jp, "geometry_columns: must be strings");
    f.geometry_names.push_back(n.get<std::string>());
  }
  if (!f.geometry_names.empty() && f.geometry_names != geometry_column_names())
    throw InputError(jp, "geometry_columns: must be empty or the pinned list (docs/formats.md §13)");
  for (const auto& s : member(j, "sets", jp, "", nlohmann::json::value_t::array))
    f.sets.push_back({text_of(s, "folder", jp, "sets[]."), text_of(s, "manifest_sha256", jp, "sets[].")});
  for (const auto& [name, t] : member(j, "talkers", jp, "", nlohmann::json::value_t::object).items()) {
    const std::string where = "talkers." + name + ".";
    TalkerFeatures tf;
    tf.talker = name;
    tf.kind = text_of(t, "kind", jp, where);
    if (tf.kind != "synthetic" && tf.kind != "video") throw InputError(jp, where + "kind: must be 'synthetic' or 'video'");
    const auto& size = member(t, "frame_size_px", jp, where, nlohmann::json::value_t::array);
    if (size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer())
      throw InputError(jp, where + "frame_size_px: must be [width, height]");
    tf.frame_width_px = size[0].get<int>();
    tf.frame_height_px = size[1].get<int>();
    tf.mouth_roi = roi_of(member(t, "mouth_roi_px", jp, where, nlohmann::json::value_t::array), jp, where + "mouth_roi_px");
    tf.roi_source = text_of(t, "roi_source", jp, where);
    f.talkers.push_back(std::move(tf));
  }
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  std::map<std::pair<std::string, std::string>, std::size_t> expected_frames;
  const auto& clips = member(j, "clips", jp, "", nlohmann::json::value_t::array);
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const std::string where = "clips[" + std::to_string(i) + "].";
    ClipFeatures c;
    c.talker = text_of(clips[i], "talker", jp, where);
    c.word = text_of(clips[i], "word", jp, where);
    c.clip_sha256 = text_of(clips[i], "clip_sha256", jp, where);
    c.fps = member(clips[i], "fps", jp, where, nlohmann::json::value_t::number_float).get<double>();
    const auto frames = member(clips[i], "frames", jp, where, nlohmann::json::value_t::number_integer).get<long long>();
    if (!f.talker(c.talker)) throw InputError(jp, where + "talker: '" + c.talker + "' is not under talkers");
    if (frames < 1) throw InputError(jp, where + "frames: must be at least 1");
    if (!(c.fps > 0)) throw InputError(jp, where + "fps: must be positive");
    const auto key = std::make_pair(c.talker, lower(c.word));
    if (index.count(key)) throw InputError(jp, where + "(talker, word) listed twice: " + c.talker + ", " + c.word);
    index[key] = f.clips.size();
    expected_frames[key] = static_cast<std::size_t>(frames);
    f.clips.push_back(std::move(c));
  }

  const CsvTable t = read_csv(csv_path);
  std::vector<std::string> header = kKeyColumns;
  header.insert(header.end(), f.appearance_names.begin(), f.appearance_names.end());
  header.insert(header.end(), f.geometry_names.begin(), f.geometry_names.end());
  t.require_exact_header(header);
  const std::string cp = csv_path.string();
  const std::size_t na = f.appearance_names.size(), ng = f.geometry_names.size();
  auto cell = [&](const CsvRow& row, std::size_t col) {
    const std::string& s = row.fields[col];
    double v = 0;
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    if (s.empty() || !(in >> v) || !in.eof() || !std::isfinite(v))
      throw InputError(SourceLocation{cp, row.line}, "column '" + header[col] + "': '" + s + "' is not a finite number");
    return v;
  };
  for (const auto& row : t.rows) {
    const std::string& talker = row.fields[0];
    const auto key = std::make_pair(talker, lower(row.fields[1]));
    const auto it = index.find(key);
    if (it == index.end())
      throw InputError(SourceLocation{cp, row.line}, "clip (" + talker + ", " + row.fields[1] + ") is not listed in " + jp);
    ClipFeatures& c = f.clips[it->second];
    const long long frame = t.integer(row, "frame");
    if (frame != static_cast<long long>(c.appearance.size()))
      throw InputError(SourceLocation{cp, row.line}, "column 'frame': expected " + std::to_string(c.appearance.size()) +
                                                         " (frames of a clip are 0, 1, ... in order), got " + row.fields[2]);
    (void)t.number(row, "time_s");
    std::vector<double> a(na);
    for (std::size_t k = 0; k < na; ++k) a[k] = cell(row, 4 + k);
    c.appearance.push_back(std::move(a));
    const bool synthetic = f.talker(talker)->kind == "synthetic";
    if (ng && synthetic) {
      std::vector<double> g(ng);
      for (std::size_t k = 0; k < ng; ++k) g[k] = cell(row, 4 + na + k);
      c.geometry.push_back(std::move(g));
    } else {
      for (std::size_t k = 0; k < ng; ++k)
        if (!row.fields[4 + na + k].empty())
          throw InputError(SourceLocation{cp, row.line}, "column '" + header[4 + na + k] +
                                                             "': must be empty for a video talker (no head to measure)");
    }
  }
  for (const auto& [key, n] : expected_frames) {
    const ClipFeatures& c = f.clips[index[key]];
    if (c.appearance.size() != n)
      throw InputError(cp, "clip (" + c.talker + ", " + c.word + ") has " + std::to_string(c.appearance.size()) +
                               " rows; " + jp + " says " + std::to_string(n) + " frames");
  }
  std::sort(f.talkers.begin(), f.talkers.end(), [](const auto& a, const auto& b) { return a.talker < b.talker; });
  std::sort(f.clips.begin(), f.clips.end(), [](const auto& a, const auto& b) {
    return std::tie(a.talker, a.word) < std::tie(b.talker, b.word);
  });
  return f;
}

void VisibleFeatures::write(const fs::path& dir) const {
  fs::create_directories(dir);
  std::vector<std::string> header = kKeyColumns;
  header.insert(header.end(), appearance_names.begin(), appearance_names.end());
  header.insert(header.end(), geometry_names.begin(), geometry_names.end());
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : clips) {
    for (std::size_t k = 0; k < c.frames(); ++k) {
      std::vector<std::string> r = {c.talker, c.word, std::to_string(k), format_number(static_cast<double>(k) / c.fps)};
      for (double v : c.appearance[k]) r.push_back(format_number(v));
      for (std::size_t g = 0; g < geometry_names.size(); ++g)
        r.push_back(c.geometry.empty() ? std::string() : format_number(c.geometry[k][g]));
      rows.push_back(std::move(r));
    }
  }
  Json j;
  j["format"] = kFeaturesFormat;
  j["software_version"] = software_version;
  j["appearance"] = {{"method", appearance_method}, {"columns", appearance_names}};
  j["geometry_columns"] = geometry_names;
  Json sets_json = Json::array();
  for (const auto& s : sets) sets_json.push_back({{"folder", s.folder}, {"manifest_sha256", s.manifest_sha256}});
  j["sets"] = sets_json;
  Json talkers_json = Json::object();
  for (const auto& t : talkers) {
    const MouthRoi& r = t.mouth_roi;
    talkers_json[t.talker] = {{"kind", t.kind},
                              {"frame_size_px", {t.frame_width_px, t.frame_height_px}},
                              {"mouth_roi_px", {r.x_px, r.y_px, r.width_px, r.height_px}},
                              {"roi_source", t.roi_source}};
  }
  j["talkers"] = talkers_json;
  Json clips_json = Json::array();
  for (const auto& c : clips)
    clips_json.push_back({{"talker", c.talker}, {"word", c.word}, {"clip_sha256", c.clip_sha256},
                          {"fps", c.fps}, {"frames", c.frames()}});
  j["clips"] = clips_json;
  // features.json marks a complete folder: remove it first, write it last.
  fs::remove(dir / kJsonName);
  write_csv(dir / kCsvName, header, rows);
  write_file_atomically(dir / kJsonName, j.dump(2) + "\n");
}

VisibleFeatures merge(const std::vector<VisibleFeatures>& parts, const std::vector<fs::path>& dirs) {
  VisibleFeatures out;
  std::map<std::pair<std::string, std::string>, std::size_t> owner;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const VisibleFeatures& p = parts[i];
    if (i == 0) {
      out.software_version = p.software_version;
      out.appearance_method = p.appearance_method;
      out.appearance_names = p.appearance_names;
    } else if (p.appearance_names != out.appearance_names || p.appearance_method != out.appearance_method) {
      throw InputError((dirs[i] / kJsonName).string(), "appearance: differs from that of " + (dirs[0] / kJsonName).string() +
                                                           " (features must be measured the same way to be compared)");
    }
    if (!p.geometry_names.empty()) out.geometry_names = p.geometry_names;
    out.sets.insert(out.sets.end(), p.sets.begin(), p.sets.end());
    for (const auto& t : p.talkers) {
      if (const TalkerFeatures* seen = out.talker(t.talker); seen && !(seen->mouth_roi == t.mouth_roi))
        throw InputError((dirs[i] / kJsonName).string(), "talkers." + t.talker + ": also in another folder with another mouth region");
      if (!out.talker(t.talker)) out.talkers.push_back(t);
    }
    for (const auto& c : p.clips) {
      const auto key = std::make_pair(c.talker, lower(c.word));
      if (auto it = owner.find(key); it != owner.end())
        throw InputError((dirs[i] / kJsonName).string(), "clip (" + c.talker + ", " + c.word + ") is also in " +
                                                             (dirs[it->second] / kJsonName).string());
      owner[key] = i;
      out.clips.push_back(c);
    }
  }
  // Geometry columns are all or none per folder; a merged set keeps them where measured.
  for (auto& c : out.clips)
    if (!out.geometry_names.empty() && !c.geometry.empty() && c.geometry.front().size() != out.geometry_names.size())
      throw InputError("features", "geometry columns differ between folders");
  std::sort(out.talkers.begin(), out.talkers.end(), [](const auto& a, const auto& b) { return a.talker < b.talker; });
  std::sort(out.clips.begin(), out.clips.end(), [](const auto& a, const auto& b) {
    return std::tie(a.talker, a.word) < std::tie(b.talker, b.word);
  });
  return out;
}

}  // namespace vl::features
