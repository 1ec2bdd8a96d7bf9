# ves_add_plugin(NAME SOURCES ... [LIBRARIES ...])
# Builds one plugin module: a shared object dlopened by the loader, with the
# module entry point (ABI version + registration) linked in.
function(ves_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ves_plugin_entry ves_plugin ${P_LIBRARIES})
  set_target_properties(${name} PROPERTIES
    PREFIX "" OUTPUT_NAME "ves-${name}"
    LIBRARY_OUTPUT_DIRECTORY ${VES_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()
