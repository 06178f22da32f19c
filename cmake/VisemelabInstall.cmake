# `cmake --install build --prefix P`: the front in P/bin, the stage executables in
# P/libexec/visemelab (app/CMakeLists.txt), and here the data they read by default under
# P/share/visemelab, in the same layout as the source tree so that vl::data_path()
# (common/include/visemelab/common/paths.hpp) finds it beside the executables.
include(GNUInstallDirs)
set(vl_share ${CMAKE_INSTALL_DATADIR}/visemelab)

install(FILES
    wordlists/lexicon.tsv wordlists/test_words.txt wordlists/practice_words.txt wordlists/README.md
  DESTINATION ${vl_share}/wordlists)
install(DIRECTORY wordlists/visemes/ DESTINATION ${vl_share}/wordlists/visemes FILES_MATCHING PATTERN "*.json")
install(DIRECTORY data/parameter_sets data/observers data/epg_layouts data/tutor DESTINATION ${vl_share}/data
  FILES_MATCHING PATTERN "*.json" PATTERN "README.md")
install(FILES docs/formats.md README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The runner's font travels with the toolkit (a booth machine may lack fonts-dejavu-core),
# with its licence.
set(VISEMELAB_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf CACHE FILEPATH
    "TrueType font the runner draws its text with, installed to share/visemelab/fonts/DejaVuSans.ttf")
if(EXISTS ${VISEMELAB_FONT})
  install(FILES ${VISEMELAB_FONT} DESTINATION ${vl_share}/fonts RENAME DejaVuSans.ttf)
  if(EXISTS /usr/share/doc/fonts-dejavu-core/copyright)
    install(FILES /usr/share/doc/fonts-dejavu-core/copyright DESTINATION ${vl_share}/fonts RENAME DejaVuSans.LICENSE)
  endif()
else()
  message(WARNING "VISEMELAB_FONT (${VISEMELAB_FONT}) does not exist: the installed runner will need "
                  "fonts-dejavu-core on the machine it runs on")
endif()
