file(GLOB VES_SHAPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.shape)
set(out ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/shapes)
set(copied)
foreach(f ${VES_SHAPES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${out}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${out}/${n} DEPENDS ${f})
  list(APPEND copied ${out}/${n})
endforeach()
add_custom_target(ves_shapes ALL DEPENDS ${copied})
# The report's plotting scripts, beside the shapes in the build tree's share/ves.
set(scripts)
foreach(n plots.py fits.py compare_plots.py)
  set(dst ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/analysis/${n})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/analysis/${n} ${dst}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/${n})
  list(APPEND scripts ${dst})
endforeach()
add_custom_target(ves_analysis ALL DEPENDS ${scripts})
# The web view's server and page (ves web), likewise.
file(GLOB VES_WEB CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/web
  ${CMAKE_CURRENT_SOURCE_DIR}/web/*.py ${CMAKE_CURRENT_SOURCE_DIR}/web/static/*)
set(web)
foreach(n ${VES_WEB})
  set(dst ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/web/${n})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/${n} ${dst}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/${n})
  list(APPEND web ${dst})
endforeach()
add_custom_target(ves_web ALL DEPENDS ${web})
