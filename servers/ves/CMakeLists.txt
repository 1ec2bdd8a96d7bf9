add_executable(ves main.cpp cli_context.cpp run_command.cpp validate_command.cpp plugins_command.cpp bench_command.cpp
  ctl_command.cpp session_command.cpp bench_ctl.cpp bench_soak.cpp bench_scale.cpp bench_costs.cpp slurm_job.cpp child_process.cpp sweep_command.cpp sweep_progress.cpp
  report_command.cpp report_categories.cpp report_cells.cpp report_compare.cpp report_folder.cpp report_labels.cpp report_table.cpp name_server.cpp frame_folder.cpp cli_checks.cpp
  python_interpreter.cpp web_command.cpp checkpoint_folder.cpp)
target_compile_definitions(ves PRIVATE VES_VERSION="${PROJECT_VERSION}")
# libOSMesa ahead of everything: see framework/render/README.md.
target_link_libraries(ves PRIVATE "$<LINK_LIBRARY:VES_KEEP,${VES_OSMESA_LIBRARY}>" ves_render ves_corba ves_results ves_plugin ves_open ves_core nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(ves PRIVATE CLI11::CLI11)
endif()
# Plugins and data are found relative to the binary; build them with it.
add_dependencies(ves construction sensors algorithms ves_xml ves_shapes ves_analysis ves_web ves-explorer ves-conductor ves-ce ves-unit)
