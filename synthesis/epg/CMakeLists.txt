# vl_epg: the geometry-independent half of synthetic electropalatography (seed section 4.6):
# electrode layouts (data/epg_layouts/), the EPG CSV, the standard EPG indices and palatograms
# (cairo). The tongue-palate contact that fills a layout's contact vectors is built elsewhere.
# See docs/formats.md §10.
add_library(vl_epg
  src/electrode.cpp
  src/layout.cpp
  src/recording.cpp
  src/epg_csv.cpp
  src/indices.cpp
  src/indices_csv.cpp
  src/palatogram.cpp)
target_include_directories(vl_epg PUBLIC include)
target_link_libraries(vl_epg PUBLIC vl_common PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)

vl_add_test(NAME epg_test
  SOURCES src/layout_test.cpp src/epg_csv_test.cpp src/indices_test.cpp src/palatogram_test.cpp
  LIBS vl_epg vl_test_support PkgConfig::CAIRO)

# vl_epg_synthetic: the geometry half, the layout's electrodes on the head's palate and the
# tongue's contacts per frame (synthetic_epg.hpp). Separate so that vl_epg (read, index, draw)
# stays free of the head.
if(TARGET vl_head)
  add_library(vl_epg_synthetic src/synthetic_epg.cpp)
  target_include_directories(vl_epg_synthetic PUBLIC include)
  target_link_libraries(vl_epg_synthetic PUBLIC vl_epg vl_head vl_synthesis)

  vl_add_test(NAME epg_synthetic_test
    SOURCES src/synthetic_epg_test.cpp src/synthetic_epg_phonetics_test.cpp
    LIBS vl_epg_synthetic)
endif()
