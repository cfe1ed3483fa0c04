cmake_minimum_required(VERSION 3.16)
project(human_friendly_robot)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings are errors on our own targets only (third-party headers are SYSTEM).
set(HFR_WARNINGS -Wall -Wextra -Wpedantic -Werror)

set(HFR_CATKIN_COMPONENTS
  roscpp nodelet pluginlib tf2 tf2_ros tf2_geometry_msgs rosgraph_msgs
  std_msgs geometry_msgs sensor_msgs nav_msgs visualization_msgs
  diagnostic_msgs diagnostic_updater)
find_package(catkin REQUIRED COMPONENTS ${HFR_CATKIN_COMPONENTS} message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Java REQUIRED COMPONENTS Development)
include(UseJava)

# LCM 1.3.1 ships pkg-config only; lcm-gen is called from here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java REQUIRED)

# Debian's split OpenCV -dev packages carry headers and libraries but no
# OpenCVConfig.cmake (that comes with the full libopencv-dev meta package).
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(_m core imgproc imgcodecs videoio)
  find_library(OpenCV_${_m}_LIBRARY opencv_${_m} REQUIRED)
  list(APPEND OpenCV_LIBS ${OpenCV_${_m}_LIBRARY})
endforeach()

################################################################################
# ROS messages
add_message_files(FILES
  SensorFrame.msg PirState.msg ZoneState.msg HumanZones.msg NavigationStatus.msg GroundTruth.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hfr_common hfr_evidence hfr_control hfr_bridge hfr_config hfr_sim hfr_pipeline hfr_nodelets
  CATKIN_DEPENDS ${HFR_CATKIN_COMPONENTS} message_runtime
  DEPENDS EIGEN3)

################################################################################
# LCM wire contract: C++ headers and a Java jar generated from lcm_types/*.lcm
set(HFR_LCM_PACKAGE hfr_lcm)
file(GLOB HFR_LCM_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lcm_types/*.lcm)
set(HFR_LCM_INCLUDE_DIR ${CATKIN_DEVEL_PREFIX}/include)
set(HFR_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_java)
set(HFR_LCM_JAR ${CATKIN_DEVEL_PREFIX}/share/${PROJECT_NAME}/java/hfr_lcm_types.jar)
set(HFR_LCM_HPPS)
set(HFR_LCM_JAVAS)
foreach(_lcm ${HFR_LCM_FILES})
  get_filename_component(_type ${_lcm} NAME_WE)
  set(_hpp ${HFR_LCM_INCLUDE_DIR}/${HFR_LCM_PACKAGE}/${_type}.hpp)
  set(_java ${HFR_LCM_JAVA_DIR}/src/${HFR_LCM_PACKAGE}/${_type}.java)
  add_custom_command(OUTPUT ${_hpp}
    COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${HFR_LCM_INCLUDE_DIR} ${_lcm}
    DEPENDS ${_lcm} COMMENT "lcm-gen C++ ${_type}")
  add_custom_command(OUTPUT ${_java}
    COMMAND ${LCM_GEN} --java --jpath ${HFR_LCM_JAVA_DIR}/src ${_lcm}
    DEPENDS ${_lcm} COMMENT "lcm-gen Java ${_type}")
  list(APPEND HFR_LCM_HPPS ${_hpp})
  list(APPEND HFR_LCM_JAVAS ${_java})
endforeach()
add_custom_target(hfr_lcm_cpp ALL DEPENDS ${HFR_LCM_HPPS})
add_custom_command(OUTPUT ${HFR_LCM_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${HFR_LCM_JAVA_DIR}/classes
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HFR_LCM_JAVA_DIR}/classes
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CATKIN_DEVEL_PREFIX}/share/${PROJECT_NAME}/java
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -source 8 -target 8 -cp ${LCM_JAR}
          -d ${HFR_LCM_JAVA_DIR}/classes ${HFR_LCM_JAVAS}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${HFR_LCM_JAR} -C ${HFR_LCM_JAVA_DIR}/classes .
  DEPENDS ${HFR_LCM_JAVAS} COMMENT "javac + jar ${HFR_LCM_JAR}")
add_custom_target(hfr_lcm_java ALL DEPENDS ${HFR_LCM_JAR})

# Targets that include the generated headers.
add_library(hfr_lcm_types INTERFACE)
# Generated code is treated like a third-party header: SYSTEM, no -Werror.
target_include_directories(hfr_lcm_types SYSTEM INTERFACE ${HFR_LCM_INCLUDE_DIR})
target_link_libraries(hfr_lcm_types INTERFACE PkgConfig::LCM)
# GCC 12 reports lcm-gen's getHash() as maybe-uninitialized after inlining it
# into our code, where SYSTEM no longer shields it.
target_compile_options(hfr_lcm_types INTERFACE -Wno-maybe-uninitialized)
add_dependencies(hfr_lcm_types hfr_lcm_cpp)

################################################################################
# ROS-free core modules: one library per folder, sources globbed so that new
# files need no CMake edit. They get no catkin include dirs or libraries; the
# layering test enforces that their sources include no ROS headers.
function(hfr_core_library name folder)
  file(GLOB _src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*.cpp)
  add_library(${name} ${_src})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE ${HFR_WARNINGS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(HFR_CORE_TARGETS ${HFR_CORE_TARGETS} ${name} PARENT_SCOPE)
endfunction()

set(HFR_CORE_TARGETS)
# common: planar vocabulary, robot description, perception contract, wire structs
hfr_core_library(hfr_common common)
target_link_libraries(hfr_common PUBLIC Eigen3::Eigen)

# evidence (fusion) and control (VPF): STL + Eigen only
hfr_core_library(hfr_evidence evidence)
target_link_libraries(hfr_evidence PUBLIC hfr_common)
# The fusion cycle's loops over mass arrays and sonar rays: -O3 runs about 18 %
# fewer instructions per cycle (callgrind, bench_fusion), the same results.
target_compile_options(hfr_evidence PRIVATE -O3)
hfr_core_library(hfr_control control)
target_link_libraries(hfr_control PUBLIC hfr_common)

# bridge: LCM codec, link, validation, watchdogs, kinematics (LCM allowed, ROS not)
hfr_core_library(hfr_bridge bridge)
target_link_libraries(hfr_bridge PUBLIC hfr_common hfr_evidence hfr_lcm_types)

# config: strict YAML reading and one loader per params struct (yaml-cpp here only)
hfr_core_library(hfr_config config)
target_link_libraries(hfr_config PUBLIC hfr_common hfr_evidence hfr_control hfr_bridge yaml-cpp)

# sim: world, robot, sensors, scenario loader; OpenCV only in the renderer
hfr_core_library(hfr_sim sim)
target_include_directories(hfr_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIR})
target_link_libraries(hfr_sim PUBLIC hfr_config PRIVATE ${OpenCV_LIBS})

# pipeline: the host stack as one object (validator -> fusion -> vpf ->
# commander) and the in-process scenario run against the simulator
hfr_core_library(hfr_pipeline pipeline)
target_link_libraries(hfr_pipeline PUBLIC hfr_bridge hfr_evidence hfr_control hfr_sim)

################################################################################
# ROS side: conversions, parameter loading, wrappers, and all nodelet shims in
# one library (one nodelet_plugins.xml).
file(GLOB HFR_ROS_SRC CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/ros/*.cpp ${PROJECT_SOURCE_DIR}/src/nodelets/*.cpp)
add_library(hfr_nodelets ${HFR_ROS_SRC})
target_include_directories(hfr_nodelets PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(hfr_nodelets SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(hfr_nodelets PUBLIC ${HFR_CORE_TARGETS} ${catkin_LIBRARIES})
target_compile_options(hfr_nodelets PRIVATE ${HFR_WARNINGS})
add_dependencies(hfr_nodelets ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# ROS nodes: src/nodes/<name>.cpp -> <name> (the simulator)
file(GLOB HFR_NODE_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/nodes/*.cpp)
foreach(_node_src ${HFR_NODE_SRC})
  get_filename_component(_node ${_node_src} NAME_WE)
  add_executable(${_node} ${_node_src})
  target_link_libraries(${_node} hfr_nodelets)
  target_compile_options(${_node} PRIVATE ${HFR_WARNINGS})
  list(APPEND HFR_NODES ${_node})
endforeach()

################################################################################
# Tools: benchmarks and the scenario runner (src/tools/<name>.cpp -> <name>)
file(GLOB HFR_TOOL_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
foreach(_tool_src ${HFR_TOOL_SRC})
  get_filename_component(_tool ${_tool_src} NAME_WE)
  add_executable(${_tool} ${_tool_src})
  target_link_libraries(${_tool} ${HFR_CORE_TARGETS})
  target_compile_options(${_tool} PRIVATE ${HFR_WARNINGS})
  list(APPEND HFR_TOOLS ${_tool})
endforeach()

################################################################################
install(TARGETS ${HFR_CORE_TARGETS} hfr_nodelets ${HFR_NODES} ${HFR_TOOLS}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY ${HFR_LCM_INCLUDE_DIR}/${HFR_LCM_PACKAGE}/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/${HFR_LCM_PACKAGE})
install(FILES ${HFR_LCM_JAR} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/java)
install(DIRECTORY launch config scenarios lcm_types DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/lcm-spy scripts/netns DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/pin_cpu DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)  # launch-prefix of sim.launch

################################################################################
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch USE_TEST_DEPENDENCIES)

  # Debian's catkin links gtest without main(): add gtest_main ourselves.
  set(HFR_TEST_DEFS
    HFR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HFR_LCM_GEN="${LCM_GEN}"
    HFR_LCM_JAR="${HFR_LCM_JAR}")

  # Unit tests: test/unit/*.cpp -> test_common; test/unit/<module>/*.cpp -> test_<module>
  file(GLOB _unit_top CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)
  catkin_add_gtest(test_common ${_unit_top})
  target_link_libraries(test_common hfr_config gtest_main)
  target_compile_definitions(test_common PRIVATE ${HFR_TEST_DEFS})
  target_compile_options(test_common PRIVATE ${HFR_WARNINGS})
  foreach(_mod evidence control bridge sim pipeline ros)
    file(GLOB _unit_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/${_mod}/*.cpp)
    if(_unit_src)
      catkin_add_gtest(test_${_mod} ${_unit_src})
      if(_mod STREQUAL "ros")
        target_link_libraries(test_${_mod} hfr_nodelets gtest_main)
      else()
        target_link_libraries(test_${_mod} hfr_${_mod} hfr_config gtest_main)
      endif()
      target_compile_definitions(test_${_mod} PRIVATE ${HFR_TEST_DEFS})
      target_compile_options(test_${_mod} PRIVATE ${HFR_WARNINGS})
    endif()
  endforeach()
  # The renderer test reads the written video back with OpenCV.
  target_include_directories(test_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIR})
  target_link_libraries(test_sim ${OpenCV_LIBS})

  # LCM tests: they send datagrams, so the test command runs them inside the
  # private network namespace (scripts/netns); each refuses to run outside it.
  add_library(hfr_test_support STATIC test/lcm/netns_guard.cpp test/lcm/process.cpp)
  target_include_directories(hfr_test_support PUBLIC ${PROJECT_SOURCE_DIR}/test/lcm)
  target_compile_options(hfr_test_support PRIVATE ${HFR_WARNINGS})
  add_executable(lcm_test_peer test/lcm/lcm_test_peer.cpp)
  target_link_libraries(lcm_test_peer hfr_test_support hfr_lcm_types)
  target_compile_options(lcm_test_peer PRIVATE ${HFR_WARNINGS})
  set(HFR_SPY_PROBE_JAR ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.jar)
  add_custom_command(OUTPUT ${HFR_SPY_PROBE_JAR}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/spy_probe
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${CMAKE_CURRENT_BINARY_DIR}/spy_probe
            ${PROJECT_SOURCE_DIR}/test/lcm/SpyProbe.java
    COMMAND ${Java_JAR_EXECUTABLE} cf ${HFR_SPY_PROBE_JAR} -C ${CMAKE_CURRENT_BINARY_DIR}/spy_probe .
    DEPENDS ${PROJECT_SOURCE_DIR}/test/lcm/SpyProbe.java COMMENT "javac SpyProbe")
  add_custom_target(hfr_spy_probe DEPENDS ${HFR_SPY_PROBE_JAR})
  catkin_add_gtest(test_lcm test/lcm/test_lcm_roundtrip.cpp test/lcm/test_lcm_c99.cpp test/lcm/test_lcm_spy.cpp)
  target_link_libraries(test_lcm hfr_test_support hfr_lcm_types gtest_main)
  target_compile_definitions(test_lcm PRIVATE ${HFR_TEST_DEFS}
    HFR_LCM_TEST_PEER="$<TARGET_FILE:lcm_test_peer>" HFR_SPY_PROBE_JAR="${HFR_SPY_PROBE_JAR}")
  target_compile_options(test_lcm PRIVATE ${HFR_WARNINGS})
  add_dependencies(test_lcm lcm_test_peer hfr_lcm_java hfr_spy_probe)

  # rostests: test/rostest/*.test
  file(GLOB HFR_ROSTESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/rostest/*.test)
  file(GLOB HFR_ROSTEST_NODES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/rostest/*.cpp)
  foreach(_node_src ${HFR_ROSTEST_NODES})
    get_filename_component(_node ${_node_src} NAME_WE)
    add_executable(${_node} ${_node_src})
    target_link_libraries(${_node} hfr_nodelets hfr_test_support ${GTEST_LIBRARIES})  # own main(): ros::init
    target_compile_options(${_node} PRIVATE ${HFR_WARNINGS})
    add_dependencies(${_node} ${PROJECT_NAME}_generate_messages_cpp)
    list(APPEND HFR_ROSTEST_TARGETS ${_node})
  endforeach()
  foreach(_t ${HFR_ROSTESTS})
    add_rostest(${_t} DEPENDENCIES ${HFR_ROSTEST_TARGETS} hfr_nodelets lcm_test_peer)
  endforeach()

  # Log replay: a log of known content made at build time, replayed into the bridge.
  set(HFR_REPLAY_LOG ${CMAKE_CURRENT_BINARY_DIR}/replay_test.lcmlog)
  add_custom_command(OUTPUT ${HFR_REPLAY_LOG}
    COMMAND lcm_test_peer write-log ${HFR_REPLAY_LOG} 10
    DEPENDS lcm_test_peer COMMENT "writing the replay test log")
  add_custom_target(hfr_replay_log DEPENDS ${HFR_REPLAY_LOG})
  add_executable(bridge_replay_test test/replay/bridge_replay_test.cpp)
  target_link_libraries(bridge_replay_test hfr_nodelets hfr_test_support ${GTEST_LIBRARIES})
  target_compile_options(bridge_replay_test PRIVATE ${HFR_WARNINGS})
  add_dependencies(bridge_replay_test hfr_replay_log ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/replay/bridge_replay.test ARGS log:=${HFR_REPLAY_LOG} DEPENDENCIES bridge_replay_test hfr_nodelets)

  # Scenario checks: one template, registered once per scenario file.
  add_executable(scenario_check test/scenario/scenario_check.cpp)
  target_link_libraries(scenario_check hfr_nodelets ${GTEST_LIBRARIES})
  target_compile_options(scenario_check PRIVATE ${HFR_WARNINGS})
  add_dependencies(scenario_check ${PROJECT_NAME}_generate_messages_cpp)
  # Every scenario file; by hand: rostest human_friendly_robot scenario.test scenario:=NAME
  set(HFR_CHECKED_SCENARIOS two_humans_one_wall head_on_corridor crossing goal_near_wall heat_decoy pir_miss
    person_stops_in_path standing_person sensor_dropout command_loss u_trap)
  foreach(_scenario ${HFR_CHECKED_SCENARIOS})
    add_rostest(test/scenario/scenario.test ARGS scenario:=${_scenario}
      DEPENDENCIES scenario_check simulator hfr_nodelets)
  endforeach()

  # The messages from Python (rostopic echo, rosbag, rqt need them).
  set(_py_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-messages_from_python.xml)
  catkin_run_tests_target(rosunit messages_from_python rosunit-messages_from_python.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_messages.py --gtest_output=xml:${_py_xml}"
    DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)

  # scripts/contact_analysis counts the contacts the simulator counts.
  set(_ca_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-contact_analysis.xml)
  catkin_run_tests_target(rosunit contact_analysis rosunit-contact_analysis.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_contact_analysis.py ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/hfr_run --gtest_output=xml:${_ca_xml}"
    DEPENDENCIES hfr_run)

  # scripts/tracking_error sorts the tracks by their person's change of walk.
  set(_te_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-tracking_error.xml)
  catkin_run_tests_target(rosunit tracking_error rosunit-tracking_error.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_tracking_error.py --gtest_output=xml:${_te_xml}")

  # hfr_avoidability finds escapes where there are some and none where there are none.
  set(_av_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-avoidability.xml)
  catkin_run_tests_target(rosunit avoidability rosunit-avoidability.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_avoidability.py ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/hfr_avoidability --gtest_output=xml:${_av_xml}"
    DEPENDENCIES hfr_avoidability)

  # hfr_generate draws every kind, both ways of the corridor kind.
  set(_gen_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-generate.xml)
  catkin_run_tests_target(rosunit generate rosunit-generate.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_generate.py ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/hfr_generate --gtest_output=xml:${_gen_xml}"
    DEPENDENCIES hfr_generate)

  # scripts/compare_suites sums what hfr_run reports.
  set(_cs_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-compare_suites.xml)
  catkin_run_tests_target(rosunit compare_suites rosunit-compare_suites.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/python/test_compare_suites.py ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME} --gtest_output=xml:${_cs_xml}"
    DEPENDENCIES hfr_run hfr_generate)

  # Full-stack determinism: the same lockstep run three times, once with the
  # nodelet manager frozen again and again; the results must not differ, from
  # each other or from the in-process run. heat_decoy: its PIR triggers made
  # in-process and stack runs part when stamps differed in the last bit.
  set(_det_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/stack-lockstep_determinism.xml)
  catkin_run_tests_target(stack lockstep_determinism stack-lockstep_determinism.xml
    COMMAND "${PROJECT_SOURCE_DIR}/test/stack/lockstep_determinism.py --scenario ${PROJECT_SOURCE_DIR}/scenarios/heat_decoy.yaml --results ${_det_xml} --hfr-run ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/hfr_run --config ${PROJECT_SOURCE_DIR}/config"
    DEPENDENCIES simulator hfr_nodelets hfr_run)
endif()
