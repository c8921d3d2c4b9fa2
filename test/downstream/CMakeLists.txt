# Deliberately nothing but catkin: Eigen, yaml-cpp, MuJoCo, the C++ standard and the compile
# flags treward's ABI needs must all arrive through find_package(catkin COMPONENTS treward).
cmake_minimum_required(VERSION 3.16)
project(treward_downstream_test LANGUAGES CXX)

find_package(catkin REQUIRED COMPONENTS treward)
catkin_package()
message(STATUS "treward_DIR: ${treward_DIR}")
message(STATUS "treward_COMPILE_OPTIONS: ${treward_COMPILE_OPTIONS}")

include_directories(${catkin_INCLUDE_DIRS})
add_executable(use_treward src/use_treward.cpp)
target_link_libraries(use_treward ${catkin_LIBRARIES})
