# Start-up benchmark (bench/startup_bench.sh, run by scripts/bench.sh startup): the baseline is
# this trivial C++ program, run the same way in the same script.
add_executable(startup_trivial ${CMAKE_CURRENT_LIST_DIR}/startup_trivial.cpp)
