find_package(PkgConfig REQUIRED)
pkg_check_modules(OMNIORB REQUIRED IMPORTED_TARGET GLOBAL omniORB4 omnithread4)
find_program(OMNIIDL omniidl REQUIRED)

set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen}/ves/corba)
add_custom_command(
  OUTPUT ${gen}/ves/corba/ves.hh ${gen}/ves/corba/vesSK.cc
  COMMAND ${OMNIIDL} -bcxx -Wbh=.hh -Wbs=SK.cc -C ${gen}/ves/corba ${CMAKE_CURRENT_SOURCE_DIR}/idl/ves.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/ves.idl
  COMMENT "omniidl ves.idl")

add_library(ves_corba SHARED ${gen}/ves/corba/vesSK.cc src/orb.cpp src/servant_support.cpp src/notifier.cpp src/world_commands.cpp src/signals.cpp src/serve.cpp src/chunked_step.cpp)
target_include_directories(ves_corba PUBLIC ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ves_corba PUBLIC PkgConfig::OMNIORB ves_open)
# Generated code is not ours to warn about.
set_source_files_properties(${gen}/ves/corba/vesSK.cc PROPERTIES COMPILE_OPTIONS "-w")
