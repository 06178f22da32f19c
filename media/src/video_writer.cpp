#include "visemelab/media/video_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <mutex>

#include "ffmpeg_error.hpp"
#include "visemelab/common/atomic_file.hpp"

namespace vl::media {
namespace {

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("FFmpeg: " + what + ": " + av_error_text(code));
}

}  // namespace

struct VideoWriter::Impl {
  std::filesystem::path target, temp;
  VideoSettings settings;
  std::vector<std::int16_t> audio;
  int sample_rate_hz = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* video = nullptr;
  AVCodecContext* aac = nullptr;
  AVStream* video_stream = nullptr;
  AVStream* audio_stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* yuv = nullptr;
  AVFrame* audio_frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t frames = 0;
  std::size_t audio_next = 0;  // next sample to encode
  bool header_written = false, finished = false;

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&yuv);
    av_frame_free(&audio_frame);
    av_packet_free(&packet);
    avcodec_free_context(&video);
    avcodec_free_context(&aac);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
    }
  }

  void open_video() {
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (codec == nullptr) throw std::runtime_error("FFmpeg has no libx264 encoder");
    video = avcodec_alloc_context3(codec);
    video->width = settings.width_px;
    video->height = settings.height_px;
    video->pix_fmt = AV_PIX_FMT_YUV420P;
    const AVRational rate = av_d2q(settings.fps, 100000);
    video->time_base = av_inv_q(rate);
    video->framerate = rate;
    video->max_b_frames = 0;      // frames must come back exactly in order (docs/architecture.md, Pitfalls)
    video->gop_size = static_cast<int>(std::lround(settings.fps));
    video->thread_count = settings.threads;
    video->color_range = AVCOL_RANGE_MPEG;
    video->colorspace = AVCOL_SPC_SMPTE170M;  // what swscale's default RGB->YUV matrix is (BT.601)
    video->color_primaries = AVCOL_PRI_SMPTE170M;
    video->color_trc = AVCOL_TRC_SMPTE170M;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) video->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(video->priv_data, "preset", settings.x264_preset.c_str(), 0);
    av_opt_set(video->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
    check(avcodec_open2(video, codec, nullptr), "open libx264");
    video_stream = avformat_new_stream(format, nullptr);
    video_stream->time_base = video->time_base;
    video_stream->avg_frame_rate = rate;
    video_stream->r_frame_rate = rate;
    check(avcodec_parameters_from_context(video_stream->codecpar, video), "video stream parameters");

    yuv = av_frame_alloc();
    yuv->format = AV_PIX_FMT_YUV420P;
    yuv->width = settings.width_px;
    yuv->height = settings.height_px;
    check(av_frame_get_buffer(yuv, 0), "allocate video frame");
    sws = sws_getContext(settings.width_px, settings.height_px, AV_PIX_FMT_RGB24, settings.width_px,
                         settings.height_px, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (sws == nullptr) throw std::runtime_error("FFmpeg: no RGB -> YUV420P converter");
  }

  void open_audio() {
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (codec == nullptr) throw std::runtime_error("FFmpeg has no AAC encoder");
    aac = avcodec_alloc_context3(codec);
    aac->sample_fmt = AV_SAMPLE_FMT_FLTP;
    aac->sample_rate = sample_rate_hz;
    av_channel_layout_default(&aac->ch_layout, 1);
    aac->bit_rate = settings.audio_bitrate;
    aac->time_base = AVRational{1, sample_rate_hz};
    if (format->oformat->flags & AVFMT_GLOBALHEADER) aac->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(avcodec_open2(aac, codec, nullptr), "open AAC encoder");
    audio_stream = avformat_new_stream(format, nullptr);
    audio_stream->time_base = aac->time_base;
    check(avcodec_parameters_from_context(audio_stream->codecpar, aac), "audio stream parameters");
    audio_frame = av_frame_alloc();
    audio_frame->format = AV_SAMPLE_FMT_FLTP;
    audio_frame->sample_rate = sample_rate_hz;
    av_channel_layout_default(&audio_frame->ch_layout, 1);
    audio_frame->nb_samples = aac->frame_size;
    check(av_frame_get_buffer(audio_frame, 0), "allocate audio frame");
  }

  // Sends a frame (nullptr flushes) and writes every packet the encoder returns.
  void drain(AVCodecContext* codec, AVStream* stream, AVFrame* frame, bool is_video) {
    check(avcodec_send_frame(codec, frame), "encode");
    for (;;) {
      const int rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      check(rc, "receive packet");
      // Without a duration on every packet readers infer a wrong frame rate (docs/architecture.md, Pitfalls).
      if (is_video) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "write packet");
    }
  }

  // Encodes audio up to `until_sample` (whole encoder frames, the last one short).
  void encode_audio_until(std::size_t until_sample) {
    if (aac == nullptr) return;
    const auto frame_size = static_cast<std::size_t>(aac->frame_size);
    until_sample = std::min(until_sample, audio.size());
    while (audio_next < until_sample) {
      const std::size_t n = std::min(frame_size, audio.size() - audio_next);
      check(av_frame_make_writable(audio_frame), "audio frame writable");
      audio_frame->nb_samples = static_cast<int>(n);
      auto* plane = reinterpret_cast<float*>(audio_frame->data[0]);
      for (std::size_t i = 0; i < n; ++i) plane[i] = static_cast<float>(audio[audio_next + i]) / 32768.0f;
      audio_frame->pts = static_cast<std::int64_t>(audio_next);
      drain(aac, audio_stream, audio_frame, false);
      audio_next += n;
    }
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, const VideoSettings& settings,
                         std::span<const std::int16_t> audio, int sample_rate_hz)
    : impl_(std::make_unique<Impl>()) {
  // x264 and the muxer chat on stderr at the default level; keep only errors (once, process-wide).
  static std::once_flag quiet;
  std::call_once(quiet, [] { av_log_set_level(AV_LOG_ERROR); });
  Impl& m = *impl_;
  if (settings.width_px % 2 || settings.height_px % 2 || settings.width_px < 16 || settings.height_px < 16) {
    throw std::invalid_argument("VideoWriter: width and height must be even and at least 16");
  }
  if (!(settings.fps > 0.0)) throw std::invalid_argument("VideoWriter: fps must be > 0");
  m.target = path;
  m.temp = path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(::getpid()));
  m.settings = settings;
  m.audio.assign(audio.begin(), audio.end());
  m.sample_rate_hz = sample_rate_hz;
  check(avformat_alloc_output_context2(&m.format, nullptr, "mp4", m.temp.c_str()), "MP4 muxer");
  m.open_video();
  if (!m.audio.empty()) {
    if (sample_rate_hz <= 0) throw std::invalid_argument("VideoWriter: audio needs a sample rate");
    m.open_audio();
  }
  m.packet = av_packet_alloc();
  check(avio_open(&m.format->pb, m.temp.c_str(), AVIO_FLAG_WRITE), "open " + m.temp.string());
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  const int rc = avformat_write_header(m.format, &options);
  av_dict_free(&options);
  check(rc, "write MP4 header");
  m.header_written = true;
}

VideoWriter::~VideoWriter() = default;

std::int64_t VideoWriter::frames_written() const { return impl_->frames; }

void VideoWriter::add_frame(const RgbFrameView& frame) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("VideoWriter::add_frame after finish()");
  if (frame.width != m.settings.width_px || frame.height != m.settings.height_px) {
    throw std::invalid_argument("VideoWriter::add_frame: frame size differs from the clip's");
  }
  check(av_frame_make_writable(m.yuv), "video frame writable");
  const std::uint8_t* src[1] = {frame.pixels};
  const int stride[1] = {frame.width * 3};
  sws_scale(m.sws, src, stride, 0, frame.height, m.yuv->data, m.yuv->linesize);
  m.yuv->pts = m.frames;
  m.drain(m.video, m.video_stream, m.yuv, true);
  ++m.frames;
  // Keep the audio abreast of the video so the muxer interleaves without piling up packets.
  if (m.aac != nullptr) {
    const double until_s = static_cast<double>(m.frames) / m.settings.fps;
    m.encode_audio_until(static_cast<std::size_t>(until_s * m.sample_rate_hz));
  }
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.drain(m.video, m.video_stream, nullptr, true);
  if (m.aac != nullptr) {
    m.encode_audio_until(m.audio.size());
    m.drain(m.aac, m.audio_stream, nullptr, false);
  }
  check(av_write_trailer(m.format), "write MP4 trailer");
  check(avio_closep(&m.format->pb), "close " + m.temp.string());
  commit_file(m.temp, m.target);
  m.finished = true;
}

}  // namespace vl::media
