file(GLOB VES_SHAPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.shape)
set(out ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/shapes)
set(copied)
foreach(f ${VES_SHAPES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${out}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${out}/${n} DEPENDS ${f})
  list(APPEND copied ${out}/${n})
endforeach()
add_custom_target(ves_shapes ALL DEPENDS ${copied})
# The report's plotting script, beside the shapes in the build tree's share/ves.
set(plots ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/analysis/plots.py)
add_custom_command(OUTPUT ${plots} COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/analysis/plots.py ${plots}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/plots.py)
add_custom_target(ves_analysis ALL DEPENDS ${plots})
