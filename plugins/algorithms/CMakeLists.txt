ves_add_plugin(algorithms SOURCES src/communicating_blocks.cpp src/vff.cpp src/builder.cpp LIBRARIES ves_construction)
