cmake_minimum_required(VERSION 3.25)
project(nearest_block CXX)
find_package(VES REQUIRED)
ves_add_plugin(nearest-block SOURCES nearest_block.cpp)
