# vl_analysis: trials CSV -> scores, viseme confusion matrices, the pinned statistics with
# bootstrap intervals, information transfer, viseme classes from data, cairo plots, the HTML
# report, and comparisons across experiments. See docs/formats.md for the outputs.
add_library(vl_analysis
  src/trials.cpp
  src/scoring.cpp
  src/confusion_matrix.cpp
  src/statistics.cpp
  src/bootstrap.cpp
  src/information_transfer.cpp
  src/clustering.cpp
  src/plot_canvas.cpp
  src/plots.cpp
  src/report_html.cpp
  src/analysis_report.cpp
  src/simulation_note.cpp
  src/comparison.cpp)
target_include_directories(vl_analysis PUBLIC include)
target_link_libraries(vl_analysis PUBLIC vl_common vl_wordlists PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)

vl_add_test(NAME analysis_test
  SOURCES src/trials_test.cpp src/scoring_test.cpp src/statistics_test.cpp src/bootstrap_test.cpp
          src/information_transfer_test.cpp src/clustering_test.cpp src/analysis_report_test.cpp src/comparison_test.cpp
          src/simulation_note_test.cpp
  LIBS vl_analysis vl_test_support nlohmann_json::nlohmann_json PkgConfig::CAIRO)
