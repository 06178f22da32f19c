# The stimulus-set generator (synthetic rendering and natural-video indexing) is its own
# library so that the manifest (vl_stimuli) stays free of GL and FFmpeg for its readers.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/generator)
