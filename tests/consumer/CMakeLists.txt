# A project outside the tree that uses an installed TableShade, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(TableShadeConsumer LANGUAGES C CXX)
find_package(TableShade REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE TableShade::Core)
