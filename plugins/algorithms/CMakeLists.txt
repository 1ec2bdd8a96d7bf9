ves_add_plugin(algorithms SOURCES src/communicating_blocks.cpp src/learning_structure.cpp src/block_kinds.cpp src/ordered_holes.cpp src/vff.cpp src/builder.cpp LIBRARIES ves_construction)
