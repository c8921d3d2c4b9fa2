cmake_minimum_required(VERSION 3.16)
project(treward LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------
# Build settings: release-grade by default (optimised, warnings on).
# ---------------------------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Native tuning is opt-in: binaries must run on any x86-64 box CI or a user has.
option(TREWARD_NATIVE "Compile with -march=native" OFF)
# TREWARD_ARCH_FLAGS change Eigen's alignment (part of the ABI): they are exported to every
# package that uses treward (cmake/treward-extras.cmake.in), which must compile with them too.
set(TREWARD_ARCH_FLAGS "")
if(TREWARD_NATIVE)
  set(TREWARD_ARCH_FLAGS -march=native)
else()
  # AVX2/FMA are baseline on every x86-64 machine this project targets; fall back if absent.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mavx2 -mfma" TREWARD_HAS_AVX2)
  if(TREWARD_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set(TREWARD_ARCH_FLAGS -mavx2 -mfma)
  endif()
endif()
add_compile_options(${TREWARD_ARCH_FLAGS})
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib rosbag std_msgs sensor_msgs nav_msgs geometry_msgs visualization_msgs tf2 tf2_msgs tf2_ros message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost REQUIRED)

add_message_files(DIRECTORY msg FILES
  Monomial.msg RewardModel.msg RewardStamped.msg State.msg Trajectory.msg FeatureSelection.msg
  EpisodeReturn.msg IrlProgress.msg SweepProgress.msg RunFile.msg)
add_service_files(DIRECTORY srv FILES
  SelectFeatures.srv AmendWeights.srv GetRewardModel.srv SaveRewardModel.srv AbortRun.srv DeliverRun.srv)
generate_messages(DEPENDENCIES std_msgs)

# yaml-cpp, MuJoCo, Threads and the TREWARD_ARCH_FLAGS reach users of treward through
# cmake/treward-extras.cmake.in (their CMake configs export targets, which DEPENDS cannot pass on).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES treward_core treward_io treward_rl treward_sim treward_learn treward_ros
  CATKIN_DEPENDS roscpp roslib rosbag std_msgs sensor_msgs nav_msgs geometry_msgs visualization_msgs tf2 tf2_msgs tf2_ros message_runtime
  DEPENDS EIGEN3
  CFG_EXTRAS treward-extras.cmake)

# Package directories the ROS-free layers fall back on (io::packageDirs(), after the
# environment, the ROS package path and the install beside the library): the source tree, then
# the configured install prefix. Defined for this one file so a new prefix rebuilds only it.
set_source_files_properties(src/io/package_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TREWARD_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";TREWARD_INSTALL_SHARE_DIR=\"${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}\"")

# ---------------------------------------------------------------------------------------------
# Layers. Each layer is one library built from every .cpp in its folder.
#   core: the math (Eigen, Boost.Math headers, std).  io: files, YAML, the task file, export.
#   rl: core, io.  sim: MuJoCo.  ros: roscpp/rosbag/tf2 + the others.
# ---------------------------------------------------------------------------------------------
# treward_layer(NAME DEPS...): library treward_NAME from every .cpp in src/NAME.
set(TREWARD_LIBS "")
macro(treward_layer name)
  file(GLOB _src CONFIGURE_DEPENDS src/${name}/*.cpp)
  if(_src)
    add_library(treward_${name} ${_src})
    set(VIS_${name} PUBLIC)
  else()  # header-only (or not written yet)
    add_library(treward_${name} INTERFACE)
    set(VIS_${name} INTERFACE)
  endif()
  target_include_directories(treward_${name} ${VIS_${name}} include)
  target_link_libraries(treward_${name} ${VIS_${name}} ${ARGN})
  list(APPEND TREWARD_LIBS treward_${name})
endmacro()

treward_layer(core Threads::Threads)
target_include_directories(treward_core SYSTEM ${VIS_core} ${EIGEN3_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
# io: every file treward reads or writes (YAML configs, reward and selection files, the task
# file, package paths, the exported code) and the ROS-free selection step that writes them.
treward_layer(io treward_core yaml-cpp ${CMAKE_DL_LIBS})
treward_layer(rl treward_core treward_io)
# bf16 products (sac.precision: bf16) through oneDNN, Debian's libdnnl-dev (scripts/setup).
# Debian's dnnl CMake package requires OpenCL's development files, so the library and header
# are looked up directly; its OpenMP runtime is linked, not -fopenmp (which would turn on
# Eigen's own threading in the fp32 kernel). Without oneDNN, sac.precision: bf16 is refused.
find_library(TREWARD_DNNL_LIB dnnl)
find_path(TREWARD_DNNL_INCLUDE dnnl.hpp)
find_package(OpenMP QUIET)
if(TREWARD_DNNL_LIB AND TREWARD_DNNL_INCLUDE AND OpenMP_CXX_FOUND)
  set(TREWARD_HAVE_DNNL ON)
  target_compile_definitions(treward_rl PRIVATE TREWARD_HAVE_DNNL)
  target_include_directories(treward_rl SYSTEM PRIVATE ${TREWARD_DNNL_INCLUDE})
  target_link_libraries(treward_rl PRIVATE ${TREWARD_DNNL_LIB} ${OpenMP_CXX_LIBRARIES})
else()
  set(TREWARD_HAVE_DNNL OFF)
  message(STATUS "treward: no oneDNN (libdnnl-dev): sac.precision bf16 is not available in this build")
endif()
treward_layer(sim treward_core treward_io mujoco::mujoco Threads::Threads)
# learn: loops that join rl and sim (SAC training on a task, rollouts, IRL, evaluation)
treward_layer(learn treward_core treward_io treward_rl treward_sim)
treward_layer(ros treward_learn ${catkin_LIBRARIES})
target_include_directories(treward_ros SYSTEM ${VIS_ros} ${catkin_INCLUDE_DIRS})
add_dependencies(treward_ros ${PROJECT_NAME}_generate_messages_cpp)
# Generated message headers live in the devel space.
target_include_directories(treward_ros ${VIS_ros} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})

# ---------------------------------------------------------------------------------------------
# Executables: one per file in src/nodes (ROS nodes), and the offline `treward` tool whose
# sub-commands live in src/tools.
# ---------------------------------------------------------------------------------------------
file(GLOB TREWARD_NODE_SRC CONFIGURE_DEPENDS src/nodes/*.cpp)
set(TREWARD_NODES "")
foreach(src ${TREWARD_NODE_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} treward_ros)
  list(APPEND TREWARD_NODES ${name})
endforeach()

file(GLOB TREWARD_TOOL_SRC CONFIGURE_DEPENDS src/tools/*.cpp)
if(TREWARD_TOOL_SRC)
  add_executable(treward_tool ${TREWARD_TOOL_SRC})
  set_target_properties(treward_tool PROPERTIES OUTPUT_NAME treward)
  target_link_libraries(treward_tool treward_ros)
  list(APPEND TREWARD_NODES treward_tool)
endif()

file(GLOB TREWARD_BENCH_SRC CONFIGURE_DEPENDS bench/*.cpp)
# bench_gemm compares treward's kernel with oneDNN's: built only where oneDNN is installed.
if(NOT TREWARD_HAVE_DNNL)
  list(FILTER TREWARD_BENCH_SRC EXCLUDE REGEX "bench_gemm\\.cpp$")
endif()
foreach(src ${TREWARD_BENCH_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} treward_learn)
  if(name STREQUAL "bench_irl")  # reads the demo bag as `treward learn` does
    target_link_libraries(${name} treward_ros)
  endif()
  if(name STREQUAL "bench_gemm")
    target_include_directories(${name} PRIVATE ${TREWARD_DNNL_INCLUDE})
    target_link_libraries(${name} ${TREWARD_DNNL_LIB} ${OpenMP_CXX_LIBRARIES})
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
endforeach()

install(TARGETS ${TREWARD_LIBS} ${TREWARD_NODES}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/treward/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config models rviz data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
file(GLOB TREWARD_PY_SCRIPTS scripts/*.py)
catkin_install_python(PROGRAMS ${TREWARD_PY_SCRIPTS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# Example controller node (rosrun treward reward_listener.py; launch/reward_listener.launch).
catkin_install_python(PROGRAMS examples/reward_listener.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------------------------
# Tests: one gtest binary per ROS-free layer (every .cpp in test/<layer>), rostests for nodes,
# plain Python tests for scripts that need no ROS graph.
# ---------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  foreach(layer core io rl sim learn)
    file(GLOB TEST_SRC CONFIGURE_DEPENDS test/${layer}/*.cpp)
    if(TEST_SRC)
      catkin_add_gtest(test_${layer} ${TEST_SRC} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test)
      target_link_libraries(test_${layer} treward_${layer} gtest_main)
      target_compile_definitions(test_${layer} PRIVATE
        TREWARD_TEST_DIR="${PROJECT_SOURCE_DIR}/test")
    endif()
  endforeach()
  # test_io compiles the header of `treward export --format cpp` with the build's compiler.
  if(TARGET test_io)
    target_compile_definitions(test_io PRIVATE TREWARD_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
  endif()
  # test_tools: the `treward` command run as a subprocess (its options as a user types them).
  file(GLOB TOOLS_TEST_SRC CONFIGURE_DEPENDS test/tools/*.cpp)
  if(TOOLS_TEST_SRC AND TARGET treward_tool)
    catkin_add_gtest(test_tools ${TOOLS_TEST_SRC} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test)
    target_link_libraries(test_tools gtest_main)
    target_compile_definitions(test_tools PRIVATE TREWARD_TEST_DIR="${PROJECT_SOURCE_DIR}/test"
      TREWARD_CLI="$<TARGET_FILE:treward_tool>")
    add_dependencies(test_tools treward_tool)
  endif()
  # rostest node tests: every test/ros/*.test; C++ test nodes are test/ros/<name>_node.cpp
  file(GLOB ROSTEST_NODE_SRC CONFIGURE_DEPENDS test/ros/*_node.cpp)
  foreach(src ${ROSTEST_NODE_SRC})
    get_filename_component(name ${src} NAME_WE)
    add_rostest_gtest(${name}_gtest test/ros/${name}.test ${src})
    target_link_libraries(${name}_gtest treward_ros ${GTEST_LIBRARIES})
    target_compile_definitions(${name}_gtest PRIVATE TREWARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name}_gtest ${TREWARD_NODES})
  endforeach()
  file(GLOB ROSTEST_PY CONFIGURE_DEPENDS test/ros/*_py.test)
  foreach(t ${ROSTEST_PY})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${t})
    add_rostest(${rel} DEPENDENCIES ${TREWARD_NODES} ${PROJECT_NAME}_generate_messages)
  endforeach()
  # Python tests that need no ROS graph (test/python/test_*.py): plain unittest, no roscore,
  # through rosunit for the JUnit file catkin_test_results reads (test/python/unit_main.py).
  file(GLOB PY_UNIT_TESTS CONFIGURE_DEPENDS test/python/test_*.py)
  foreach(t ${PY_UNIT_TESTS})
    get_filename_component(name ${t} NAME_WE)
    catkin_run_tests_target(python ${name} python-${name}.xml
      COMMAND "${PYTHON_EXECUTABLE} ${t} --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/python-${name}.xml"
      DEPENDENCIES ${TREWARD_NODES} treward_tool ${PROJECT_NAME}_generate_messages)
  endforeach()
  # Install test (run_tests_treward_install): installs into the configured prefix and builds a
  # downstream package against it. A prefix inside the package directory would put a second copy
  # of every executable and launch file under it, which rosrun and roslaunch refuse as ambiguous
  # (so ./scripts/setup installs its .ws outside the repository); for such a prefix the test is
  # left out with a note (docs/install.md).
  option(TREWARD_INSTALL_TEST "add the install + downstream-package test to run_tests" ON)
  get_filename_component(_prefix_real "${CMAKE_INSTALL_PREFIX}" REALPATH)
  get_filename_component(_source_real "${PROJECT_SOURCE_DIR}" REALPATH)
  string(FIND "${_prefix_real}/" "${_source_real}/" _in_source)
  if(TREWARD_INSTALL_TEST AND _in_source EQUAL 0)
    message(STATUS "treward: install test left out: CMAKE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX} is "
      "inside the package directory (rosrun and roslaunch would find every file twice); configure "
      "a prefix outside ${PROJECT_SOURCE_DIR} (./scripts/setup does)")
    set(TREWARD_INSTALL_TEST OFF)
  endif()
  if(TREWARD_INSTALL_TEST)
    set(_install_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/install-test_install.xml)
    catkin_run_tests_target(install test_install install-test_install.xml
      COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/install/test_install.py --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR} --xml ${_install_xml}"
      DEPENDENCIES ${TREWARD_LIBS} ${TREWARD_NODES} ${PROJECT_NAME}_generate_messages)
  endif()
endif()
