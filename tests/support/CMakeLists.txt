# vl_test_support: what tests of every library share, so none keeps its own copy: temporary
# folders, running a program and capturing its output, and test clips made by the ffmpeg
# program (an encoder independent of ours). Test-only; links nothing of the project.
add_library(vl_test_support STATIC src/temp_dir.cpp src/process.cpp src/clip_maker.cpp)
target_include_directories(vl_test_support PUBLIC include)
