# The `sappo` tool as a user runs it: exit codes, messages, the files each command writes.
sappo_add_test(test_cli SOURCES test_cli.cpp LIBS sappo_test_support)
sappo_add_test(test_plan_cli SOURCES test_plan_cli.cpp LIBS sappo_test_support sappo::planner LABELS slow)
sappo_add_test(test_firmware_cli SOURCES test_firmware_cli.cpp LIBS sappo_test_support sappo::firmware_config)
sappo_add_test(test_verify_cli SOURCES test_verify_cli.cpp LIBS sappo_test_support sappo::geometry)
sappo_add_test(test_no_overwrite_cli SOURCES test_no_overwrite_cli.cpp LIBS sappo_test_support sappo::geometry)
sappo_add_test(test_all_or_none_cli SOURCES test_all_or_none_cli.cpp LIBS sappo_test_support sappo::firmware_config)
sappo_add_test(test_plan_outputs_cli SOURCES test_plan_outputs_cli.cpp LIBS sappo_test_support sappo::geometry LABELS slow)
sappo_add_test(test_hostile_cli SOURCES test_hostile_cli.cpp LIBS sappo_test_support)
