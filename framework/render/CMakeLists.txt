find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgViewer osgUtil osgGA osgText osgShadow)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)  # the CRC of the PNG text chunk that marks VES's pictures
find_package(JPEG REQUIRED)  # --snapshot x.jpg
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
find_library(VES_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
set(VES_OSMESA_LIBRARY ${VES_OSMESA_LIBRARY} CACHE FILEPATH "libOSMesa, linked first" FORCE)

add_library(ves_render SHARED src/osmesa_context.cpp src/scene.cpp src/renderer.cpp src/png.cpp src/jpeg.cpp src/picture_format.cpp src/video_encoder.cpp
  src/render_options.cpp src/camera_rig.cpp src/mode_palette.cpp src/unit_meshes.cpp src/shading.cpp src/overlay_lines.cpp
  src/agent_labels.cpp src/screen_panels.cpp src/render_settings.cpp src/eye_view.cpp src/multisample_target.cpp
  src/dirty_rects.cpp src/scissor_passes.cpp src/rect_clear.cpp src/incremental_shadow_map.cpp src/pixel_quads.cpp src/scene_changes.cpp)
target_include_directories(ves_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(ves_render PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS})
# libOSMesa first: OSG resolves GL entry points through the global symbol
# scope, and GLVND's libGL ahead of it gives black images with no error.
# Never link OpenGL::GL here.
target_link_libraries(ves_render PUBLIC ves_plugin PRIVATE "$<LINK_LIBRARY:VES_KEEP,${VES_OSMESA_LIBRARY}>"
                      ${OPENSCENEGRAPH_LIBRARIES} ZLIB::ZLIB JPEG::JPEG)
target_precompile_headers(ves_render PRIVATE src/pch.h)
