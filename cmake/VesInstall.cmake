# Installs VES under CMAKE_INSTALL_PREFIX with the same layout as the build tree
# (bin/, lib/, lib/ves/plugins/, share/ves/), plus headers and the CMake package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ves_open ves_core ves_plugin ves_construction ves_render ves_plugin_entry
        EXPORT VESTargets
        LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin INCLUDES DESTINATION include)
install(TARGETS ves ves-explorer ves-conductor ves-ce ves-unit RUNTIME DESTINATION bin)
install(TARGETS ves_corba LIBRARY DESTINATION lib)  # used by the servers, not part of the plugin SDK
install(TARGETS construction sensors actuators algorithms diffusion camera python foraging LIBRARY DESTINATION ${VES_PLUGIN_SUBDIR})
foreach(dir framework/open framework/core framework/plugin framework/render plugins/construction)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION include)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/xml/schema/ DESTINATION ${VES_SHARE_SUBDIR}/schema)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/xml/scenarios/ DESTINATION ${VES_SHARE_SUBDIR}/scenarios)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/xml/sweeps/ DESTINATION ${VES_SHARE_SUBDIR}/sweeps)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/shapes/ DESTINATION ${VES_SHARE_SUBDIR}/shapes)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/analysis/ DESTINATION ${VES_SHARE_SUBDIR}/analysis)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/web/ DESTINATION ${VES_SHARE_SUBDIR}/web PATTERN README.md EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/doc/ DESTINATION ${VES_SHARE_SUBDIR}/doc)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/examples/ DESTINATION ${VES_SHARE_SUBDIR}/examples)
# The CORBA surface, for clients in other languages (share/doc/corba-clients.md).
install(FILES ${PROJECT_SOURCE_DIR}/framework/corba/idl/ves.idl DESTINATION ${VES_SHARE_SUBDIR}/idl)

install(EXPORT VESTargets NAMESPACE VES:: DESTINATION lib/cmake/VES)
# The installed package states the ABI that abi.h defines; a change there reconfigures.
set(abi_header ${PROJECT_SOURCE_DIR}/framework/plugin/include/ves/plugin/abi.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${abi_header})
file(STRINGS ${abi_header} abi_line REGEX "^#define VES_PLUGIN_ABI [0-9]+$")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" VES_PLUGIN_ABI "${abi_line}")
if(NOT VES_PLUGIN_ABI MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${abi_header}: no '#define VES_PLUGIN_ABI <number>' line")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VESConfig.cmake.in ${CMAKE_BINARY_DIR}/VESConfig.cmake
                              INSTALL_DESTINATION lib/cmake/VES)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/VESConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/VESConfig.cmake ${CMAKE_BINARY_DIR}/VESConfigVersion.cmake DESTINATION lib/cmake/VES)
