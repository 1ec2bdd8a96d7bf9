# What VES reads from share/ves at run time, copied into the build tree's
# share/ves so binaries find it exactly as they would in an install prefix.

# Copies each of `names` (paths below from_dir) to share/ves/<subdir>/, and
# appends the copies to the list named by out.
function(ves_copy_into_share out from_dir subdir)
  set(copies ${${out}})
  foreach(n ${ARGN})
    set(dst ${CMAKE_BINARY_DIR}/${VES_SHARE_SUBDIR}/${subdir}/${n})
    add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy ${from_dir}/${n} ${dst} DEPENDS ${from_dir}/${n})
    list(APPEND copies ${dst})
  endforeach()
  set(${out} ${copies} PARENT_SCOPE)
endfunction()

file(GLOB VES_SHAPES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/shapes ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.shape)
set(shapes)
ves_copy_into_share(shapes ${CMAKE_CURRENT_SOURCE_DIR}/shapes shapes ${VES_SHAPES})
add_custom_target(ves_shapes ALL DEPENDS ${shapes})
# The report's plotting scripts.
set(scripts)
ves_copy_into_share(scripts ${CMAKE_CURRENT_SOURCE_DIR}/analysis analysis plots.py fits.py compare_plots.py categories.py)
add_custom_target(ves_analysis ALL DEPENDS ${scripts})
# The web view's server and page (ves web).
file(GLOB VES_WEB CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/web
  ${CMAKE_CURRENT_SOURCE_DIR}/web/*.py ${CMAKE_CURRENT_SOURCE_DIR}/web/static/*)
set(web)
ves_copy_into_share(web ${CMAKE_CURRENT_SOURCE_DIR}/web web ${VES_WEB})
add_custom_target(ves_web ALL DEPENDS ${web})
# The Python controllers' examples, where an install has them (ves bench
# scale's diffusion-python runs one).
file(GLOB VES_PYTHON_CONTROLLERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/examples/python-controllers
  ${CMAKE_CURRENT_SOURCE_DIR}/examples/python-controllers/*.py ${CMAKE_CURRENT_SOURCE_DIR}/examples/python-controllers/*.xml)
set(python_controllers)
ves_copy_into_share(python_controllers ${CMAKE_CURRENT_SOURCE_DIR}/examples/python-controllers examples/python-controllers ${VES_PYTHON_CONTROLLERS})
add_custom_target(ves_python_controllers ALL DEPENDS ${python_controllers})
