find_package(benchmark REQUIRED)
file(GLOB GLTUTOR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(GLTUTOR_BENCH_SOURCES)
  add_executable(gltutor_bench ${GLTUTOR_BENCH_SOURCES})
  target_link_libraries(gltutor_bench PRIVATE gltutor_core PkgConfig::OSMESA benchmark::benchmark)
endif()

# The whole UI (ImGui over the render core) drawn offscreen: frame-time median and p95.
if(TARGET gltutor_ui)
  add_executable(gltutor_ui_bench ui_bench.cpp)
  target_link_libraries(gltutor_ui_bench PRIVATE gltutor_ui PkgConfig::IMGUI PkgConfig::OSMESA)
endif()

# `gltutor grade` over a class of 200 answers files: the wall time of the real executable.
add_executable(gltutor_grade_bench grade_bench.cpp)
target_link_libraries(gltutor_grade_bench PRIVATE gltutor_core)
target_compile_definitions(gltutor_grade_bench PRIVATE GLTUTOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(gltutor_grade_bench gltutor gltutor-headless)

# A student's shader in the window: recompile to first frame, a GLSL literal's drag against a C
# number's, typing in the editor.
if(TARGET gltutor_ui)
  add_executable(gltutor_shader_bench shader_bench.cpp)
  target_link_libraries(gltutor_shader_bench PRIVATE gltutor_ui PkgConfig::IMGUI PkgConfig::OSMESA)
endif()

# The window while a 4-million-triangle OBJ loads on a worker, against idle; the autosave's
# cost to the UI thread, on it and on the session writer's worker.
if(TARGET gltutor_ui)
  add_executable(gltutor_load_bench load_bench.cpp)
  target_include_directories(gltutor_load_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(gltutor_load_bench PRIVATE gltutor_ui PkgConfig::IMGUI PkgConfig::OSMESA)
endif()
