#include "visemelab/media/decoded_clip.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/imgutils.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <string>

#include "ffmpeg_error.hpp"
#include "visemelab/common/error.hpp"

namespace vl::media {
namespace {

struct FormatCloser { void operator()(AVFormatContext* c) const { avformat_close_input(&c); } };
struct CodecCloser { void operator()(AVCodecContext* c) const { avcodec_free_context(&c); } };
struct FrameFree { void operator()(AVFrame* f) const { av_frame_free(&f); } };
struct PacketFree { void operator()(AVPacket* p) const { av_packet_free(&p); } };
struct SwsFree { void operator()(SwsContext* s) const { sws_freeContext(s); } };
struct SwrFree { void operator()(SwrContext* s) const { swr_free(&s); } };

using CodecPtr = std::unique_ptr<AVCodecContext, CodecCloser>;

CodecPtr open_decoder(const std::filesystem::path& path, AVStream* stream) {
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec) throw InputError(path.string(), "no decoder for stream " + std::to_string(stream->index));
  CodecPtr ctx(avcodec_alloc_context3(codec));
  avcodec_parameters_to_context(ctx.get(), stream->codecpar);
  ctx->pkt_timebase = stream->time_base;
  if (int e = avcodec_open2(ctx.get(), codec, nullptr); e < 0) {
    throw InputError(path.string(), "cannot open decoder: " + av_error_text(e));
  }
  return ctx;
}

class Decoder {
 public:
  Decoder(const std::filesystem::path& path, const AudioFormat* audio_out, bool want_video = true)
      : path_(path), audio_out_(audio_out), want_video_(want_video) {}

  DecodedClip run() {
    AVFormatContext* raw = nullptr;
    if (int e = avformat_open_input(&raw, path_.c_str(), nullptr, nullptr); e < 0) {
      throw InputError(path_.string(), "cannot open clip: " + av_error_text(e));
    }
    fmt_.reset(raw);
    if (int e = avformat_find_stream_info(raw, nullptr); e < 0) {
      throw InputError(path_.string(), "cannot read stream info: " + av_error_text(e));
    }
    clip_.path = path_;
    if (want_video_) open_video(raw);

    if (audio_out_) {
      aindex_ = av_find_best_stream(raw, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
      if (aindex_ < 0) throw InputError(path_.string(), "no audio stream (feedback needs the clip's audio)");
      audio_ = open_decoder(path_, raw->streams[aindex_]);
      clip_.audio_codec = avcodec_get_name(raw->streams[aindex_]->codecpar->codec_id);
      AVChannelLayout out_layout;
      av_channel_layout_default(&out_layout, audio_out_->channels);
      SwrContext* swr = nullptr;
      int e = swr_alloc_set_opts2(&swr, &out_layout, AV_SAMPLE_FMT_FLT, audio_out_->sample_rate_hz,
                                  &audio_->ch_layout, audio_->sample_fmt, audio_->sample_rate, 0, nullptr);
      if (e < 0 || swr_init(swr) < 0) {
        swr_free(&swr);
        throw InputError(path_.string(), "cannot set up audio resampling");
      }
      swr_.reset(swr);
      clip_.audio_format = *audio_out_;
    }

    std::unique_ptr<AVPacket, PacketFree> pkt(av_packet_alloc());
    frame_.reset(av_frame_alloc());
    while (true) {
      int e = av_read_frame(raw, pkt.get());
      if (e == AVERROR_EOF) break;
      if (e < 0) throw InputError(path_.string(), "read error: " + av_error_text(e));
      if (video_ && pkt->stream_index == vindex_) send(video_.get(), pkt.get(), true);
      else if (audio_ && pkt->stream_index == aindex_) send(audio_.get(), pkt.get(), false);
      av_packet_unref(pkt.get());
    }
    if (video_) send(video_.get(), nullptr, true);
    if (audio_) {
      send(audio_.get(), nullptr, false);
      flush_resampler();
    }
    if (want_video_ && clip_.frames.empty()) throw InputError(path_.string(), "no video frames decoded");
    return std::move(clip_);
  }

 private:
  void open_video(AVFormatContext* raw) {
    vindex_ = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (vindex_ < 0) throw InputError(path_.string(), "no video stream");
    AVStream* vs = raw->streams[vindex_];
    video_ = open_decoder(path_, vs);
    AVRational rate = vs->avg_frame_rate.num > 0 ? vs->avg_frame_rate : vs->r_frame_rate;
    if (rate.num <= 0 || rate.den <= 0) throw InputError(path_.string(), "video stream has no frame rate");
    clip_.fps = av_q2d(rate);
    video_time_base_s_ = av_q2d(vs->time_base);
    clip_.width = video_->width;
    clip_.height = video_->height;
  }

  void send(AVCodecContext* ctx, AVPacket* pkt, bool is_video) {
    if (int e = avcodec_send_packet(ctx, pkt); e < 0 && e != AVERROR_EOF) {
      throw InputError(path_.string(), std::string("decode error (") + (is_video ? "video" : "audio") +
                                           "): " + av_error_text(e));
    }
    while (true) {
      int e = avcodec_receive_frame(ctx, frame_.get());
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
      if (e < 0) throw InputError(path_.string(), "decode error: " + av_error_text(e));
      if (is_video) take_video(*frame_);
      else take_audio(*frame_);
      av_frame_unref(frame_.get());
    }
  }

  void take_video(const AVFrame& f) {
    if (!sws_) {
      sws_.reset(sws_getContext(f.width, f.height, static_cast<AVPixelFormat>(f.format), clip_.width,
                                clip_.height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr));
      if (!sws_) throw InputError(path_.string(), "cannot convert video frames to RGB");
    }
    // swscale's vector code writes whole blocks of pixels: for a width that is not a multiple of
    // its block (16 px and more) the last row runs past width x 3 bytes, so the buffer is padded
    // and then cut to the picture (a 488 px wide clip corrupted the heap without it).
    const std::size_t bytes = static_cast<std::size_t>(clip_.width) * clip_.height * 3;
    constexpr std::size_t kSwscalePadding = 256;
    std::vector<std::uint8_t> rgb(bytes + kSwscalePadding);
    std::uint8_t* dst[4] = {rgb.data(), nullptr, nullptr, nullptr};
    int stride[4] = {clip_.width * 3, 0, 0, 0};
    sws_scale(sws_.get(), f.data, f.linesize, 0, f.height, dst, stride);
    rgb.resize(bytes);
    clip_.frames.push_back(std::move(rgb));
    clip_.frame_pts_s.push_back(static_cast<double>(f.best_effort_timestamp) * video_time_base_s_);
  }

  void take_audio(const AVFrame& f) {
    clip_.audio_source_duration_s += static_cast<double>(f.nb_samples) / f.sample_rate;
    convert(const_cast<const std::uint8_t**>(f.extended_data), f.nb_samples);
  }

  void flush_resampler() { convert(nullptr, 0); }

  void convert(const std::uint8_t** in, int in_samples) {
    const int room = swr_get_out_samples(swr_.get(), in_samples);
    if (room <= 0) return;
    const int ch = audio_out_->channels;
    const std::size_t old = clip_.audio.size();
    clip_.audio.resize(old + static_cast<std::size_t>(room) * ch);
    std::uint8_t* out = reinterpret_cast<std::uint8_t*>(clip_.audio.data() + old);
    const int got = swr_convert(swr_.get(), &out, room, in, in_samples);
    if (got < 0) throw InputError(path_.string(), "audio resampling failed");
    clip_.audio.resize(old + static_cast<std::size_t>(got) * ch);
  }

  std::filesystem::path path_;
  const AudioFormat* audio_out_;
  bool want_video_;
  DecodedClip clip_;
  std::unique_ptr<AVFormatContext, FormatCloser> fmt_;
  CodecPtr video_, audio_;
  int vindex_ = -1, aindex_ = -1;
  double video_time_base_s_ = 0;
  std::unique_ptr<AVFrame, FrameFree> frame_;
  std::unique_ptr<SwsContext, SwsFree> sws_;
  std::unique_ptr<SwrContext, SwrFree> swr_;
};

}  // namespace

DecodedClip decode_clip(const std::filesystem::path& path, const AudioFormat* audio_out) {
  return Decoder(path, audio_out).run();
}

std::vector<float> decode_audio(const std::filesystem::path& path, const AudioFormat& audio_out) {
  return Decoder(path, &audio_out, /*want_video=*/false).run().audio;
}

}  // namespace vl::media
