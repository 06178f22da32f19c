# vl_media: clips in and out through FFmpeg's libraries. VideoWriter encodes the renderer's
# frames and the speech into H.264 + AAC MP4 (render/); decode_clip reads a clip completely
# into memory as RGB frames and resampled PCM (the runner before it shows a clip, the stimulus
# generator when it verifies the natural talker's recordings). One library, so the FFmpeg
# conventions (BT.601 tagging, no B-frames, packet durations; docs/architecture.md) live in one place.
add_library(vl_media
  src/decoded_clip.cpp
  src/video_writer.cpp)
target_include_directories(vl_media PUBLIC include)
target_link_libraries(vl_media PUBLIC vl_common PRIVATE PkgConfig::FFMPEG)

# Decodes clips made by the ffmpeg program (an independent encoder).
vl_add_test(NAME media_test
  SOURCES src/decoded_clip_test.cpp
  LIBS vl_media vl_test_support)

# vl_time_stretch: PCM slowed (or sped up) at its pitch by Rubber Band (time_stretch.hpp), for the
# tutor's slowed playback. A library of its own, so only what stretches loads librubberband.
add_library(vl_time_stretch src/time_stretch.cpp)
target_include_directories(vl_time_stretch PUBLIC include)
target_link_libraries(vl_time_stretch PUBLIC vl_common PRIVATE PkgConfig::RUBBERBAND)

# Sines whose length, pitch and level are measured, and espeak-ng's words.
vl_add_test(NAME time_stretch_test
  SOURCES src/time_stretch_test.cpp
  LIBS vl_time_stretch vl_speech vl_test_support)
