# The `ves` Python module for Debian's python3: build/python works with
# PYTHONPATH; cmake --install puts it in <prefix>/lib/python3/dist-packages.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(ves_python NO_EXTRAS ves_module.cpp remote.cpp)  # no LTO: slow on 2 cores, and nothing to gain
set_target_properties(ves_python PROPERTIES OUTPUT_NAME ves LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
                      BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../..")
# libOSMesa first, as for every rendering binary (framework/render/README.md).
target_link_libraries(ves_python PRIVATE "$<LINK_LIBRARY:VES_KEEP,${VES_OSMESA_LIBRARY}>" ves_render ves_plugin ves_corba
                      ves_open ves_core)
target_compile_definitions(ves_python PRIVATE VES_OSMESA_LIBRARY_PATH="${VES_OSMESA_LIBRARY}")
install(TARGETS ves_python LIBRARY DESTINATION lib/python3/dist-packages)
