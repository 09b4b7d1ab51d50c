find_package(GTest REQUIRED)
file(GLOB GLTUTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gltutor_tests ${GLTUTOR_TEST_SOURCES})
# The web page's plain-C++ rules (what ?lesson= may name), checked here where they build natively.
target_sources(gltutor_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/web/site_paths.cpp)
target_link_libraries(gltutor_tests PRIVATE gltutor_core PkgConfig::OSMESA GTest::gtest_main)
# The tests' own code only drives the program, whose code keeps the build's flags: at -O1 with
# line tables (failures name their file and line either way) it compiles in two thirds of the
# time of -O2 -g, and the tests are half of the build.
if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo" AND NOT GLTUTOR_SANITIZE)
  target_compile_options(gltutor_tests PRIVATE -O1 -g1)
endif()
target_compile_definitions(gltutor_tests PRIVATE
  GLTUTOR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GLTUTOR_MODELS_DIR="${PROJECT_SOURCE_DIR}/data/models"
  GLTUTOR_BINARY_DIR="${PROJECT_BINARY_DIR}"
  GLTUTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLTUTOR_PROJECT_VERSION="${PROJECT_VERSION}"
  GLTUTOR_CMAKE_COMMAND="${CMAKE_COMMAND}")
# The code export tests compile C as a student would (the GLUT programs) and against
# libOSMesa alone (the snippet harness, tests/harness/).
list(JOIN OSMESA_CFLAGS " " GLTUTOR_OSMESA_CFLAGS_TEXT)
list(JOIN OSMESA_LDFLAGS " " GLTUTOR_OSMESA_LDFLAGS_TEXT)
target_compile_definitions(gltutor_tests PRIVATE
  GLTUTOR_C_COMPILER="${CMAKE_C_COMPILER}"
  GLTUTOR_OSMESA_CFLAGS="${GLTUTOR_OSMESA_CFLAGS_TEXT}"
  GLTUTOR_OSMESA_LDFLAGS="${GLTUTOR_OSMESA_LDFLAGS_TEXT}")
include(GoogleTest)
gtest_discover_tests(gltutor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_dependencies(gltutor_tests gltutor gltutor-headless gltutor_man gltutor_icon)
# The UI tests draw the whole window offscreen (ImGui over OSMesa, test_ui.cpp) and drive the
# real window under Xvfb with xdotool (test_window.cpp).
if(TARGET gltutor_ui)
  target_link_libraries(gltutor_tests PRIVATE gltutor_ui PkgConfig::IMGUI)
endif()
