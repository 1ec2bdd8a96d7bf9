add_library(ves_plugin SHARED
  src/arena.cpp src/kind.cpp src/plugin.cpp src/params.cpp src/registry.cpp src/loader.cpp src/agent.cpp src/simulation.cpp src/reading_noise.cpp src/scenario_check.cpp src/world_limits.cpp src/fault_schedule.cpp src/run.cpp src/sweep_check.cpp
   src/parameter_catalogue.cpp src/plugin_state.cpp src/checkpoint.cpp src/measure.cpp src/device_fields.cpp src/scatter.cpp src/start_spots.cpp src/script_policy.cpp)
target_include_directories(ves_plugin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ves_plugin PUBLIC ves_core ves_open PRIVATE ${CMAKE_DL_LIBS} TBB::tbb)

# Linked into each plugin module by ves_add_plugin().
add_library(ves_plugin_entry STATIC src/module_entry.cpp)
target_link_libraries(ves_plugin_entry PUBLIC ves_plugin)
set_target_properties(ves_plugin_entry PROPERTIES CXX_VISIBILITY_PRESET hidden)

# Checkpoints record the release that made them.
set_source_files_properties(src/checkpoint.cpp PROPERTIES COMPILE_DEFINITIONS VES_VERSION="${PROJECT_VERSION}")
