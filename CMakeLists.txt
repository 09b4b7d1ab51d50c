cmake_minimum_required(VERSION 3.25)
project(gltutor VERSION 0.1.0 LANGUAGES C CXX)

# One build for the windowed tutor, its headless twin and the tests.
#
# The libGL / libOSMesa trap: libOSMesa exports every gl* symbol itself, so one process that
# links both resolves glLightfv to whichever library comes first. We therefore build core/ and
# ui/ as static libraries that call gl* but link no GL, and link them twice:
#   gltutor           GLFW + libGL   (the window)
#   gltutor-headless  libOSMesa only (render, sweep, tests); `gltutor render` runs it.
# GLU is not used by core (it pulls in libOpenGL): gluPerspective/gluLookAt are computed in
# core/render/glmath.cpp and loaded with glMultMatrixd, as GLU itself does.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GLTUTOR_WERROR "Treat warnings as errors" OFF)
option(GLTUTOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLTUTOR_TESTS "Build the tests" ON)
option(GLTUTOR_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GLTUTOR_WERROR)
  add_compile_options(-Werror)
endif()

# The web page (emcmake cmake, as scripts/web.sh runs it) is a build of its own.
if(EMSCRIPTEN)
  include(cmake/web.cmake)
  return()
endif()
if(GLTUTOR_FUZZ)
  # Coverage instrumentation for everything the fuzzers reach, with ASan and UBSan watching.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLTUTOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC's flow analysis sees through the sanitizers' checks poorly and reports
  # maybe-uninitialized inside libstdc++ (<regex>, <optional>); the normal build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)

# Where the program looks for the DejaVu Sans Mono font (fonts-dejavu-core, a dependency of
# the Debian package: its path is Debian's, not the build tree's).
set(GLTUTOR_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf" CACHE FILEPATH "Monospaced font")

# ---- where things are, installed and in the build tree ---------------------------------------
#   PREFIX/bin/gltutor                          build/gltutor
#   PREFIX/libexec/gltutor/gltutor-headless     build/gltutor-headless
#   PREFIX/share/gltutor/models/*.obj, *.mtl    build/share/gltutor/models/ (copied at configure)
# Each executable finds the others relative to itself (core/models/data_dir.h, app/cli.cpp), so no
# prefix and no build-tree path is baked in, and an installed tree can be moved.
include(GNUInstallDirs)
if(NOT CMAKE_INSTALL_DATADIR STREQUAL "share")
  message(FATAL_ERROR "gltutor looks for its data in share/gltutor beside or above its executables; "
                      "CMAKE_INSTALL_DATADIR must be share")
endif()
set(GLTUTOR_HELPER_DIR "${CMAKE_INSTALL_LIBEXECDIR}/gltutor")
file(RELATIVE_PATH GLTUTOR_HELPER_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_LIBEXECDIR}/gltutor")
set(GLTUTOR_MODEL_FILES soccerball.obj soccerball.mtl al.obj al.mtl)
foreach(f ${GLTUTOR_MODEL_FILES})
  configure_file(data/models/${f} ${PROJECT_BINARY_DIR}/share/gltutor/models/${f} COPYONLY)
endforeach()

# ---- core: state, command list, executor, reference equation, models, OSMesa, PNG ----------
# One folder per role (docs/architecture.md): state/, code/, render/, lighting/, image/, models/, ...
file(GLOB_RECURSE GLTUTOR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(gltutor_core STATIC ${GLTUTOR_CORE_SOURCES})
target_include_directories(gltutor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gltutor_core PRIVATE GLTUTOR_FONT="${GLTUTOR_FONT}")
# The exported code's header comment names the version that wrote it.
set_source_files_properties(core/code/export.cpp core/code/export_gl33.cpp PROPERTIES COMPILE_DEFINITIONS GLTUTOR_VERSION="${PROJECT_VERSION}")
# core calls gl* and OSMesa* but links no GL: each executable picks its GL.
target_include_directories(gltutor_core PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(gltutor_core PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::STB
                      PNG::PNG tinyobjloader::tinyobjloader)

# ---- ui: Dear ImGui panels over core ---------------------------------------------------------
file(GLOB_RECURSE GLTUTOR_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
if(GLTUTOR_UI_SOURCES)
  add_library(gltutor_ui STATIC ${GLTUTOR_UI_SOURCES})
  target_include_directories(gltutor_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${IMGUI_INCLUDE_DIRS})
  target_compile_definitions(gltutor_ui PUBLIC GLTUTOR_FONT="${GLTUTOR_FONT}")
  target_link_libraries(gltutor_ui PUBLIC gltutor_core)
  set(GLTUTOR_HAVE_UI ON)
endif()

# ---- executables -----------------------------------------------------------------------------
add_executable(gltutor-headless app/headless_main.cpp app/cli.cpp app/lesson_commands.cpp app/grade_report.cpp
               app/shader_commands.cpp app/headless.cpp)
target_link_libraries(gltutor-headless PRIVATE gltutor_core PkgConfig::OSMESA CLI11::CLI11)
target_compile_definitions(gltutor-headless PRIVATE GLTUTOR_HEADLESS=1)

file(GLOB GLTUTOR_WINDOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/window*.cpp)
add_executable(gltutor app/main.cpp app/cli.cpp app/lesson_commands.cpp app/shader_commands.cpp app/glfw_keys.cpp ${GLTUTOR_WINDOW_SOURCES})
target_link_libraries(gltutor PRIVATE gltutor_core CLI11::CLI11 glfw OpenGL::GL)
target_compile_definitions(gltutor PRIVATE GLTUTOR_HELPER_FROM_BINDIR="${GLTUTOR_HELPER_FROM_BINDIR}")
if(GLTUTOR_HAVE_UI)
  target_link_libraries(gltutor PRIVATE gltutor_ui PkgConfig::IMGUI)
  target_compile_definitions(gltutor PRIVATE GLTUTOR_HAVE_UI=1)
  # The headless UI renderer (benchmark, UI screenshots without X) links ImGui with OSMesa.
  target_link_libraries(gltutor-headless PRIVATE gltutor_ui PkgConfig::IMGUI)
  target_compile_definitions(gltutor-headless PRIVATE GLTUTOR_HAVE_UI=1)
endif()
add_dependencies(gltutor gltutor-headless)

# ---- version and manual page: gltutor.1 is help2man's reading of `gltutor --help` and
# `--version`, made at build time so that it never drifts from the program ---------------
set_source_files_properties(app/cli.cpp PROPERTIES COMPILE_DEFINITIONS GLTUTOR_VERSION="${PROJECT_VERSION}")
find_program(GLTUTOR_HELP2MAN help2man REQUIRED)  # Debian: help2man (scripts/deps.sh)
set(GLTUTOR_MAN_PAGE ${PROJECT_BINARY_DIR}/gltutor.1)
add_custom_command(OUTPUT ${GLTUTOR_MAN_PAGE} ${GLTUTOR_MAN_PAGE}.gz
  COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${GLTUTOR_HELP2MAN} -DPROGRAM=$<TARGET_FILE:gltutor>
          -DINCLUDE=${PROJECT_SOURCE_DIR}/app/gltutor.h2m -DOUT=${GLTUTOR_MAN_PAGE}
          -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS gltutor app/gltutor.h2m cmake/man_page.cmake
  COMMENT "Generating gltutor.1 from gltutor --help"
  VERBATIM)
add_custom_target(gltutor_man ALL DEPENDS ${GLTUTOR_MAN_PAGE})
# Installed compressed, as Debian packages carry manual pages.
install(FILES ${GLTUTOR_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The icon: a lit teapot on a transparent background, rendered by gltutor-headless itself.
set(GLTUTOR_ICON ${PROJECT_BINARY_DIR}/share/icons/hicolor/256x256/apps/gltutor.png)
add_custom_command(OUTPUT ${GLTUTOR_ICON}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/icons/hicolor/256x256/apps
  # Mesa's own allocations are not ours to answer for in a sanitizer build.
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:gltutor-headless> render
          --state ${CMAKE_CURRENT_SOURCE_DIR}/data/icon.json --size 256x256 --out ${GLTUTOR_ICON}
  DEPENDS gltutor-headless data/icon.json
  COMMENT "Rendering the icon (gltutor-headless render)" VERBATIM)
add_custom_target(gltutor_icon ALL DEPENDS ${GLTUTOR_ICON})

# ---- install: cmake --install build --prefix P; the Debian package: scripts/package.sh -----
install(TARGETS gltutor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS gltutor-headless RUNTIME DESTINATION ${GLTUTOR_HELPER_DIR})
list(TRANSFORM GLTUTOR_MODEL_FILES PREPEND data/models/ OUTPUT_VARIABLE GLTUTOR_MODEL_SOURCES)
install(FILES ${GLTUTOR_MODEL_SOURCES} DESTINATION ${CMAKE_INSTALL_DATADIR}/gltutor/models)
install(FILES data/gltutor.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${GLTUTOR_ICON} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
# The web page, when one is built (scripts/package.sh builds it and names it here): its four
# files, all a static web host needs, in share/gltutor/web.
set(GLTUTOR_WEB_PAGE_DIR "" CACHE PATH "A built web page (scripts/web.sh's build-web/) to install in share/gltutor/web")
if(GLTUTOR_WEB_PAGE_DIR)
  set(GLTUTOR_WEB_PAGE_FILES gltutor.html gltutor.js gltutor.wasm gltutor.data)
  list(TRANSFORM GLTUTOR_WEB_PAGE_FILES PREPEND ${GLTUTOR_WEB_PAGE_DIR}/)
  install(FILES ${GLTUTOR_WEB_PAGE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/gltutor/web)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gltutor)
set(CPACK_PACKAGE_VENDOR gltutor)
set(CPACK_PACKAGE_CONTACT "gltutor maintainers <gltutor@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive tutor for the OpenGL fixed-function lighting model")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Students drag the numbers in real OpenGL C code (glLightfv, glMaterialfv,\n"
    "gluLookAt) and watch a lit model change, in the spirit of the classic\n"
    "lightmaterial and lightposition tutors. It renders headless too (gltutor\n"
    "render) and exports the code as a GLUT program.")
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The Debian runtime libraries it links (dpkg-shlibdeps, from dpkg-dev), and the font it draws.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)

if(GLTUTOR_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLTUTOR_BENCH)
  add_subdirectory(bench)
endif()

# ---- fuzzers (clang, libFuzzer): -DGLTUTOR_FUZZ=ON in a build of their own -----------------
option(GLTUTOR_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(GLTUTOR_FUZZ)
  foreach(target fuzz_state fuzz_obj fuzz_glsl)
    add_executable(${target} tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE gltutor_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
