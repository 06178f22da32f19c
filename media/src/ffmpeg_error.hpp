// FFmpeg's text for one of its error codes (both the decoder and the encoder report them).
#pragma once
extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace vl::media {

inline std::string av_error_text(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace vl::media
