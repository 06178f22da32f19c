#include "visemelab/render/clip_metadata.hpp"

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"

namespace vl::render {

nlohmann::ordered_json to_json(const ClipMetadata& m) {
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const Segment& s : m.segments) {
    segments.push_back({{"phoneme", std::string(arpabet(s.phoneme))}, {"start_s", s.start_s}, {"end_s", s.end_s}});
  }
  nlohmann::ordered_json doc = {
      {"format", kClipFormat},
      {"word", m.word},
      {"segments", segments},
      {"parameter_set", m.parameter_set},
      {"parameter_set_path", m.parameter_set_path},
      {"parameter_set_sha256", m.parameter_set_sha256},
      {"coarticulation_model", m.coarticulation_model},
      {"fps", m.fps},
      {"frames", m.frames},
      {"duration_s", m.duration_s},
      {"width_px", m.width_px},
      {"height_px", m.height_px},
      {"view", m.view},
      {"frame_files", m.frames_written ? "frames/%05d.png" : ""},
      {"audio", "speech.wav"},
      {"audio_source", m.audio_source},
      {"audio_sample_rate_hz", m.audio_sample_rate_hz},
      {"speech_sha256", m.speech_sha256},
      {"video", m.clip_sha256.empty() ? "" : "clip.mp4"},
      {"clip_sha256", m.clip_sha256},
      {"video_codec", m.video_codec},
      {"audio_codec", m.audio_codec},
      {"renderer", m.renderer},
      {"software_version", m.software_version},
  };
  // Only timed clips carry the key, so every other clip.json is byte for byte as before.
  if (m.timing) {
    const ClipTiming& t = *m.timing;
    doc["timing"] = {{"natural_set", t.natural_set},           {"talker", t.talker},
                     {"recording", t.recording},               {"recording_sha256", t.recording_sha256},
                     {"alignment", t.alignment},               {"alignment_sha256", t.alignment_sha256},
                     {"confidence", t.confidence}};
  }
  // Likewise only a set given per side carries the midline compromise its clip was drawn with.
  if (m.midline_blend_mm) doc["midline_blend_mm"] = *m.midline_blend_mm;
  if (m.lips) doc["lips"] = *m.lips;
  if (m.electrodes) doc["electrodes"] = *m.electrodes;
  // And only a reshaped talker's clip names the talker file it was drawn with.
  if (m.head_sha256) doc["head_sha256"] = *m.head_sha256;
  return doc;
}

ClipMetadata read_clip_metadata(const std::filesystem::path& path) {
  const std::string source = path.string();
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("not JSON: ") + e.what());
  }
  auto field = [&](const char* key) -> const nlohmann::ordered_json& {
    if (!doc.is_object() || !doc.contains(key)) throw InputError(source, std::string("missing key '") + key + "'");
    return doc.at(key);
  };
  ClipMetadata m;
  try {
    if (field("format").get<std::string>() != kClipFormat) {
      throw InputError(source, "format: expected " + std::string(kClipFormat));
    }
    m.word = field("word").get<std::string>();
    for (const auto& s : field("segments")) {
      const std::string name = s.at("phoneme").get<std::string>();
      const auto phoneme = phoneme_from_arpabet(name);
      if (!phoneme) throw InputError(source, "segments: unknown phoneme '" + name + "'");
      m.segments.push_back({*phoneme, s.at("start_s").get<double>(), s.at("end_s").get<double>()});
    }
    m.parameter_set = field("parameter_set").get<std::string>();
    m.parameter_set_path = field("parameter_set_path").get<std::string>();
    m.parameter_set_sha256 = field("parameter_set_sha256").get<std::string>();
    m.coarticulation_model = field("coarticulation_model").get<std::string>();
    m.fps = field("fps").get<double>();
    m.frames = field("frames").get<std::size_t>();
    m.duration_s = field("duration_s").get<double>();
    m.width_px = field("width_px").get<int>();
    m.height_px = field("height_px").get<int>();
    m.view = field("view").get<std::string>();
    m.frames_written = !field("frame_files").get<std::string>().empty();
    m.audio_source = field("audio_source").get<std::string>();
    m.audio_sample_rate_hz = field("audio_sample_rate_hz").get<int>();
    m.speech_sha256 = field("speech_sha256").get<std::string>();
    m.clip_sha256 = field("clip_sha256").get<std::string>();
    m.video_codec = field("video_codec").get<std::string>();
    m.audio_codec = field("audio_codec").get<std::string>();
    m.renderer = field("renderer").get<std::string>();
    m.software_version = field("software_version").get<std::string>();
    if (doc.contains("timing")) {
      const auto& t = doc.at("timing");
      m.timing = ClipTiming{t.at("natural_set").get<std::string>(),   t.at("talker").get<std::string>(),
                            t.at("recording").get<std::string>(),     t.at("recording_sha256").get<std::string>(),
                            t.at("alignment").get<std::string>(),     t.at("alignment_sha256").get<std::string>(),
                            t.at("confidence").get<double>()};
    }
    if (doc.contains("midline_blend_mm")) m.midline_blend_mm = doc.at("midline_blend_mm").get<double>();
    if (doc.contains("lips")) m.lips = doc.at("lips").get<bool>();
    if (doc.contains("electrodes")) m.electrodes = doc.at("electrodes").get<std::size_t>();
    if (doc.contains("head_sha256") && doc.at("head_sha256").get<std::string>() != "canonical")
      m.head_sha256 = doc.at("head_sha256").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("mistyped field: ") + e.what());
  }
  return m;
}

}  // namespace vl::render
