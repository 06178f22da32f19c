# Integration tests that run the built `visemelab` CLI as a user would (end to end, across
# stages). Unit tests live beside the code of each stage.
vl_add_test(NAME cli_test SOURCES src/cli_test.cpp src/run_command.cpp LIBS vl_common vl_synthesis)
add_dependencies(cli_test visemelab)
