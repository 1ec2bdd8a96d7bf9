find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests run from build/bin, so they find schemas and plugins the way ves does.
function(ves_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ves_plugin ves_core ves_open ves_construction)
  target_compile_definitions(${name} PRIVATE VES_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             VES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} ves)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ves_unit_test(open_test unit/open_test.cpp)
ves_unit_test(core_test unit/core_test.cpp unit/point_index_test.cpp)
target_include_directories(core_test PRIVATE ${BULLET_INCLUDE_DIRS})
ves_unit_test(physics_regions_test unit/physics_regions_test.cpp)
ves_unit_test(plugin_test unit/plugin_test.cpp unit/wheel_turning_test.cpp ${PROJECT_SOURCE_DIR}/plugins/foraging/src/wheel_turning.cpp)
ves_unit_test(construction_test unit/construction_test.cpp)
ves_unit_test(rules_2008_test unit/rules_2008_test.cpp)
ves_unit_test(camera_test unit/camera_test.cpp)
ves_unit_test(render_test unit/render_test.cpp unit/render_incremental_test.cpp)
target_link_libraries(render_test PRIVATE "$<LINK_LIBRARY:VES_KEEP,${VES_OSMESA_LIBRARY}>" ves_render)

# Modules made only for the loader tests, in their own plugin directories.
add_library(test_wrong_abi MODULE unit/fixtures/wrong_abi_plugin.cpp)
target_link_libraries(test_wrong_abi PRIVATE ves_plugin_entry ves_plugin)
target_compile_definitions(test_wrong_abi PRIVATE VES_PLUGIN_ABI=999)
set_target_properties(test_wrong_abi PROPERTIES PREFIX "" OUTPUT_NAME "ves-wrong-abi"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/wrong-abi CXX_VISIBILITY_PRESET hidden)
add_library(test_duplicate MODULE unit/fixtures/duplicate_plugin.cpp)
target_link_libraries(test_duplicate PRIVATE ves_plugin_entry ves_plugin)
set_target_properties(test_duplicate PROPERTIES PREFIX "" OUTPUT_NAME "ves-duplicate"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/duplicate CXX_VISIBILITY_PRESET hidden)
add_library(test_crashing MODULE unit/fixtures/crashing_controller.cpp)
target_link_libraries(test_crashing PRIVATE ves_plugin_entry ves_plugin)
set_target_properties(test_crashing PROPERTIES PREFIX "" OUTPUT_NAME "ves-crashing"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/crashing CXX_VISIBILITY_PRESET hidden)
add_dependencies(plugin_test test_wrong_abi test_duplicate test_crashing)
add_library(test_visual_hook MODULE unit/fixtures/visual_hook_plugin.cpp)
target_link_libraries(test_visual_hook PRIVATE ves_plugin_entry ves_plugin ves_render ${OPENSCENEGRAPH_LIBRARIES})
target_include_directories(test_visual_hook PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
set_target_properties(test_visual_hook PROPERTIES PREFIX "" OUTPUT_NAME "ves-visual-hook"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/visual-hook CXX_VISIBILITY_PRESET hidden)
add_dependencies(render_test test_visual_hook)
target_compile_definitions(render_test PRIVATE VES_TEST_PLUGINS="${CMAKE_BINARY_DIR}/test-plugins")
target_compile_definitions(plugin_test PRIVATE VES_TEST_PLUGINS="${CMAKE_BINARY_DIR}/test-plugins")

# Whole-command tests: the ves binary on real scenarios.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(t hostile_python python_controllers foraging_world readme_commands readme_paths first_hour sensor_noise agent_groups output_nodes session_hardening sweep_hardening checkpoint_forgery block_kinds cli_bad_input fidelity report_compare python_module web_view checkpoint thesis_matrix same_frame_attach builder_traps determinism second_scenario bad_scenarios render_outputs session_control session_naming sweeps report_numbers hostile_inputs frames_folder large_world session_rebuild thread_determinism world_scenarios)
  add_test(NAME ${t} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/${t}.py
           --ves $<TARGET_FILE:ves> --source ${PROJECT_SOURCE_DIR} --data ${CMAKE_CURRENT_SOURCE_DIR}/data)
endforeach()
set_tests_properties(thesis_matrix sweeps PROPERTIES TIMEOUT 900)
# The swarm-sized diamond with every block kind: hours, so only with VES_LONG_TESTS=1.
add_test(NAME block_kinds_large COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/block_kinds_large.py
         --ves $<TARGET_FILE:ves> --source ${PROJECT_SOURCE_DIR} --data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(block_kinds_large PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 7200 LABELS long)
add_test(NAME sweep_netns COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_netns.py
         --ves $<TARGET_FILE:ves> --source ${PROJECT_SOURCE_DIR} --data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(sweep_netns PROPERTIES SKIP_RETURN_CODE 77)
# ves sweep --slurm against a real one-node Slurm the test starts itself.
add_test(NAME sweep_slurm COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_slurm.py
         --ves $<TARGET_FILE:ves> --source ${PROJECT_SOURCE_DIR} --data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS servers)
add_test(NAME sdk COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/sdk.py
         --ves $<TARGET_FILE:ves> --source ${PROJECT_SOURCE_DIR} --data ${CMAKE_CURRENT_SOURCE_DIR}/data --build ${CMAKE_BINARY_DIR})
set_tests_properties(sdk PROPERTIES TIMEOUT 900)

# The servers' tests: ThreadSanitizer runs these (scripts/sanitize thread).
set_tests_properties(session_control session_naming session_rebuild session_hardening sweep_hardening hostile_inputs hostile_python sweeps sweep_netns
                     PROPERTIES LABELS servers)
set_tests_properties(hostile_inputs PROPERTIES TIMEOUT 900)

# A short soak: a session under mixed load answers every call and keeps its
# descriptors (the full 10-minute figures come from ves bench soak).
add_test(NAME soak_short COMMAND ves bench soak --minutes 0.3)
set_tests_properties(soak_short PROPERTIES LABELS servers TIMEOUT 300)

# Every fuzz target for 20 s, built with clang in a folder of its own.
add_test(NAME fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz 20)
set_tests_properties(fuzz PROPERTIES LABELS fuzz TIMEOUT 1800 ENVIRONMENT VES_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz)
