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
