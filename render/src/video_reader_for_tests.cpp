#include "video_reader_for_tests.hpp"

#include <stdexcept>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace vl::render::testing {

DecodedClip decode_clip(const std::filesystem::path& path) {
  DecodedClip out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open " + path.string());
  avformat_find_stream_info(format, nullptr);
  const int vi = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const int ai = av_find_best_stream(format, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (vi < 0) throw std::runtime_error("no video stream in " + path.string());
  AVCodecContext* contexts[2] = {nullptr, nullptr};
  for (int k = 0; k < 2; ++k) {
    const int index = k == 0 ? vi : ai;
    if (index < 0) continue;
    const AVCodecParameters* par = format->streams[index]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    contexts[k] = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(contexts[k], par);
    if (avcodec_open2(contexts[k], codec, nullptr) < 0) throw std::runtime_error("cannot open decoder");
  }
  const AVStream* vs = format->streams[vi];
  out.video_fps = av_q2d(vs->avg_frame_rate);
  if (ai >= 0) {
    out.has_audio = true;
    out.audio_codec = avcodec_get_name(format->streams[ai]->codecpar->codec_id);
  }
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  std::int64_t audio_samples = 0;
  auto receive = [&](int k) {
    while (avcodec_receive_frame(contexts[k], frame) == 0) {
      if (k == 1) {
        audio_samples += frame->nb_samples;
        continue;
      }
      Image img(frame->width, frame->height);
      sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      std::uint8_t* dst[1] = {img.rgb.data()};
      const int stride[1] = {img.width_px * 3};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      out.frames.push_back(std::move(img));
      out.frame_pts_s.push_back(static_cast<double>(frame->best_effort_timestamp) * av_q2d(vs->time_base));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    const int k = packet->stream_index == vi ? 0 : (packet->stream_index == ai ? 1 : -1);
    if (k >= 0) {
      avcodec_send_packet(contexts[k], packet);
      receive(k);
    }
    av_packet_unref(packet);
  }
  for (int k = 0; k < 2; ++k) {
    if (contexts[k] == nullptr) continue;
    avcodec_send_packet(contexts[k], nullptr);
    receive(k);
  }
  if (contexts[1] != nullptr) out.audio_duration_s = static_cast<double>(audio_samples) / contexts[1]->sample_rate;
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&contexts[0]);
  avcodec_free_context(&contexts[1]);
  avformat_close_input(&format);
  return out;
}

}  // namespace vl::render::testing
