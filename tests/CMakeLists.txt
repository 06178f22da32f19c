# Integration tests that run the built `visemelab` CLI as a user would (end to end, across
# stages). Unit tests live beside the code of each stage.
vl_add_test(NAME cli_test SOURCES src/cli_test.cpp src/run_command.cpp LIBS vl_common vl_synthesis)
add_dependencies(cli_test visemelab)
# The example observer through plan, simulate and analyze (data/observers/README.md).
vl_add_test(NAME example_observer_test SOURCES src/example_observer_test.cpp src/run_command.cpp
  LIBS vl_common nlohmann_json::nlohmann_json)
add_dependencies(example_observer_test visemelab)
