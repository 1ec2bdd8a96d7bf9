cmake_minimum_required(VERSION 3.25)
project(compact_builder CXX)
find_package(VES REQUIRED)
ves_add_plugin(compact-builder SOURCES compact_builder.cpp)
