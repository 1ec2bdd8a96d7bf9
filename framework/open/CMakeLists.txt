add_library(ves_open SHARED
  src/element.cpp src/element_difference.cpp src/document_error.cpp src/document_reader.cpp src/xml_writer.cpp
  src/parameter_path.cpp src/value_text.cpp src/install_layout.cpp
  src/scenario.cpp src/scenario_loader.cpp src/command.cpp src/state.cpp src/result.cpp src/sweep.cpp src/event.cpp src/plain_message.cpp
  src/output_target.cpp src/nearest_name.cpp)
target_include_directories(ves_open PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ves_open PRIVATE XercesC::XercesC)
