// vl::tutor::InternalVisemes (internal_visemes.hpp).
#include "visemelab/tutor/internal_visemes.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"

namespace vl::tutor {
namespace {

using json = nlohmann::json;
constexpr const char* kFormat = "visemelab.internal-visemes.v1";

struct Reader {
  std::string source;
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const { throw InputError(source, path + ": " + problem); }
  const json& member(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "must be an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path + "." + key, "missing");
    return *it;
  }
  std::string text(const json& obj, const std::string& key, const std::string& path) const {
    const json& v = member(obj, key, path);
    if (!v.is_string() || v.get<std::string>().empty()) fail(path + "." + key, "must be a non-empty string");
    return v.get<std::string>();
  }
  Phoneme phoneme(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "must be an ARPAbet phoneme");
    const auto p = phoneme_from_arpabet(v.get<std::string>());
    if (!p) fail(path, "'" + v.get<std::string>() + "' is not an ARPAbet phoneme");
    return *p;
  }
  void only(const json& obj, std::initializer_list<const char*> keys, const std::string& path) const {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; })) fail(path + "." + it.key(), "unknown key");
  }
};

InternalViseme read_viseme(const Reader& r, const json& v, const std::string& at) {
  r.only(v, {"name", "phonemes", "representative", "lips", "views", "phases", "child", "therapist"}, at);
  InternalViseme out;
  out.name = r.text(v, "name", at);
  const json& ph = r.member(v, "phonemes", at);
  if (!ph.is_array() || ph.empty()) r.fail(at + ".phonemes", "must be a non-empty array");
  for (std::size_t k = 0; k < ph.size(); ++k) out.phonemes.push_back(r.phoneme(ph[k], at + ".phonemes[" + std::to_string(k) + "]"));
  out.representative = r.phoneme(r.member(v, "representative", at), at + ".representative");
  if (std::find(out.phonemes.begin(), out.phonemes.end(), out.representative) == out.phonemes.end())
    r.fail(at + ".representative", "/" + std::string(arpabet(out.representative)) + "/ is not one of the viseme's phonemes");
  const json& lips = r.member(v, "lips", at);
  if (!lips.is_boolean()) r.fail(at + ".lips", "must be true or false");
  out.lips = lips.get<bool>();
  const json& views = r.member(v, "views", at);
  if (!views.is_array() || views.empty() || views.size() > 2) r.fail(at + ".views", "must list one or two views (Table 2: at most two)");
  for (std::size_t k = 0; k < views.size(); ++k) {
    const std::string vat = at + ".views[" + std::to_string(k) + "]";
    r.only(views[k], {"view", "preferred"}, vat);
    const std::string name = r.text(views[k], "view", vat);
    VisemeView view;
    try {
      view.view = render::inside_view_from_name(name);
    } catch (const OptionError&) {
      r.fail(vat + ".view", "'" + name + "' is not a view (front, side, side-cut, top)");
    }
    if (views[k].contains("preferred")) {
      if (!views[k]["preferred"].is_boolean()) r.fail(vat + ".preferred", "must be true or false");
      view.preferred = views[k]["preferred"].get<bool>();
    }
    out.views.push_back(view);
  }
  const auto preferred = std::count_if(out.views.begin(), out.views.end(), [](const VisemeView& x) { return x.preferred; });
  if (preferred != 1) r.fail(at + ".views", "exactly one view must be preferred, " + std::to_string(preferred) + " are");
  std::stable_partition(out.views.begin(), out.views.end(), [](const VisemeView& x) { return x.preferred; });
  if (v.contains("phases")) {
    const json& phases = v["phases"];
    if (!phases.is_array() || phases.size() < 2) r.fail(at + ".phases", "must list at least two phases");
    for (std::size_t k = 0; k < phases.size(); ++k) {
      const std::string pat = at + ".phases[" + std::to_string(k) + "]";
      r.only(phases[k], {"name", "phoneme"}, pat);
      out.phases.push_back({r.text(phases[k], "name", pat), r.phoneme(r.member(phases[k], "phoneme", pat), pat + ".phoneme")});
    }
  }
  out.child = r.text(v, "child", at);
  out.therapist = r.text(v, "therapist", at);
  return out;
}

}  // namespace

InternalVisemes InternalVisemes::load(const std::filesystem::path& path) {
  const Reader r{path.string()};
  json doc;
  try {
    doc = json::parse(read_file(path));
  } catch (const json::exception& e) {
    throw InputError(r.source, std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object()) r.fail("(top)", "must be an object");
  r.only(doc, {"format", "description", "visemes"}, "(top)");
  if (r.text(doc, "format", "(top)") != kFormat) r.fail("format", std::string("must be \"") + kFormat + "\"");
  const json& list = r.member(doc, "visemes", "(top)");
  if (!list.is_array() || list.empty()) r.fail("visemes", "must be a non-empty array");
  InternalVisemes out;
  std::map<Phoneme, std::string> owner;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = "visemes[" + std::to_string(k) + "]";
    InternalViseme v = read_viseme(r, list[k], at);
    for (Phoneme p : v.phonemes)
      if (const auto [it, fresh] = owner.emplace(p, v.name); !fresh)
        r.fail(at + ".phonemes", "/" + std::string(arpabet(p)) + "/ is already in '" + it->second + "'");
    if (out.named(v.name)) r.fail(at + ".name", "'" + v.name + "' is given twice");
    out.visemes_.push_back(std::move(v));
  }
  return out;
}

std::filesystem::path InternalVisemes::bundled_path() { return data_root() / "data" / "tutor" / "internal_visemes.json"; }

const InternalViseme* InternalVisemes::of(Phoneme p) const {
  for (const InternalViseme& v : visemes_)
    if (std::find(v.phonemes.begin(), v.phonemes.end(), p) != v.phonemes.end()) return &v;
  return nullptr;
}

const InternalViseme* InternalVisemes::named(const std::string& name) const {
  for (const InternalViseme& v : visemes_)
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace vl::tutor
