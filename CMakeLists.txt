cmake_minimum_required(VERSION 3.25)
project(VES VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: speed is part of the spec.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(VES_SANITIZE OFF CACHE STRING "OFF, address (ASan + UBSan; ON means the same) or thread (TSan)")
set_property(CACHE VES_SANITIZE PROPERTY STRINGS OFF address thread)
option(VES_TESTS "Build the tests" ON)
option(VES_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(VES_SANITIZE STREQUAL "address" OR VES_SANITIZE STREQUAL "ON")
  # Undefined behaviour stops the program, so a test cannot pass over it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(VES_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT VES_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "VES_SANITIZE must be OFF, address or thread, not '${VES_SANITIZE}'")
endif()

# The build tree mirrors an install prefix, so binaries find plugins and schemas
# the same way in both: <prefix>/bin, <prefix>/lib/ves/plugins, <prefix>/share/ves.
set(VES_PLUGIN_SUBDIR lib/ves/plugins)
set(VES_SHARE_SUBDIR share/ves)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(VES_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${VES_PLUGIN_SUBDIR})
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_BUILD_RPATH "$ORIGIN/../lib")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib;$ORIGIN/../..")

find_package(XercesC REQUIRED)
find_package(Bullet REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# Debian's Python, which python3-numpy and the other python3-* packages are
# for (another python3 earlier on PATH, a pyenv's, has none of them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(TBB REQUIRED)  # oneTBB: the parallel sense and control phases

include(cmake/VesPlugin.cmake)

# $<LINK_LIBRARY:VES_KEEP,lib>: link lib even if nothing references it yet, in
# place. Used to put libOSMesa ahead of GLVND's libGL (framework/render/README.md).
set(CMAKE_LINK_LIBRARY_USING_VES_KEEP "LINKER:--push-state,--no-as-needed" "<LINK_ITEM>" "LINKER:--pop-state")
set(CMAKE_LINK_LIBRARY_USING_VES_KEEP_SUPPORTED TRUE)

add_subdirectory(framework/open)
add_subdirectory(framework/core)
add_subdirectory(framework/plugin)
add_subdirectory(framework/render)
add_subdirectory(framework/corba)
add_subdirectory(plugins)
add_subdirectory(servers)
add_subdirectory(xml)
add_subdirectory(share)
add_subdirectory(python)

include(cmake/VesInstall.cmake)

if(VES_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VES_BENCHMARKS)
  add_subdirectory(bench)
endif()
