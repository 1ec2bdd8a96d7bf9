# libFuzzer targets for every reader of untrusted text. A project of its own,
# built with clang by scripts/fuzz (the main build uses g++ and no fuzzer
# runtime); it compiles the readers' sources straight from the tree.
cmake_minimum_required(VERSION 3.25)
project(VESFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(XercesC REQUIRED)

get_filename_component(top ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-g -O1 ${sanitizers} -fsanitize=fuzzer-no-link)
add_link_options(${sanitizers} -fsanitize=fuzzer)

file(GLOB open_sources ${top}/framework/open/src/*.cpp)
add_library(fuzz_open STATIC ${open_sources})
target_include_directories(fuzz_open PUBLIC ${top}/framework/open/include)
target_link_libraries(fuzz_open PUBLIC XercesC::XercesC)

add_library(fuzz_shape_lib STATIC ${top}/plugins/construction/src/shape.cpp)
target_include_directories(fuzz_shape_lib PUBLIC ${top}/plugins/construction/include ${top}/framework/core/include)

foreach(t scenario sweep command state shape parameter_path set_value)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_open)
  target_compile_definitions(fuzz_${t} PRIVATE VES_FUZZ_SCHEMA="${top}/xml/schema/ves.xsd"
                                               VES_FUZZ_SCENARIO="${top}/xml/scenarios/thesis-testcase.xml")
endforeach()
target_link_libraries(fuzz_shape PRIVATE fuzz_shape_lib)

# The kernel's checkpoint state: the core's sources and Bullet.
find_package(Bullet REQUIRED)
file(GLOB core_sources ${top}/framework/core/src/*.cpp)
add_executable(fuzz_world_state fuzz_world_state.cpp ${core_sources})
target_include_directories(fuzz_world_state PRIVATE ${top}/framework/core/include ${top}/framework/core/src ${BULLET_INCLUDE_DIRS})
target_link_libraries(fuzz_world_state PRIVATE fuzz_open ${BULLET_LIBRARIES})

# A forged checkpoint's kernel state, then sensing and stepping (rays as the
# sensors cast them).
add_executable(fuzz_checkpoint_core fuzz_checkpoint_core.cpp ${core_sources})
target_include_directories(fuzz_checkpoint_core PRIVATE ${top}/framework/core/include ${top}/framework/core/src ${BULLET_INCLUDE_DIRS})
target_link_libraries(fuzz_checkpoint_core PRIVATE fuzz_open ${BULLET_LIBRARIES})

# A Python controller's saved state, read back by its host code (host.py) in
# an embedded interpreter, as a restore does.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, which python3-numpy is for (as the main build)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Embed)
add_executable(fuzz_python_state fuzz_python_state.cpp)
target_link_libraries(fuzz_python_state PRIVATE Python3::Python)
target_compile_definitions(fuzz_python_state PRIVATE VES_FUZZ_HOST="${top}/plugins/python/src/host.py")
