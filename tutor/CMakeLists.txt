# vl_tutor: the speech tutor's data (seed section 9): the internal visemes with their views and
# instructions (data/tutor/internal_visemes.json; docs/formats.md §14).
add_library(vl_tutor src/internal_visemes.cpp)
target_include_directories(vl_tutor PUBLIC include)
target_link_libraries(vl_tutor PUBLIC vl_common PRIVATE nlohmann_json::nlohmann_json)

vl_add_test(NAME tutor_test SOURCES src/internal_visemes_test.cpp LIBS vl_tutor vl_test_support)
