# web.cmake: gltutor as a web page (emcmake cmake; scripts/web.sh does it all).
#
# The same core/ and ui/ as the desktop, compiled to WebAssembly by Debian's emscripten. WebGL 2
# has no fixed function, so the views are drawn by the GLSL ES port of the fixed-function
# emulator (core/render/gl33.h); what needs fixed function or OSMesa (core/render/render.cpp, execute_gl.cpp,
# offscreen.cpp, sweep.cpp, core/lessons/grade.cpp) stays out, and so do the lecturer's grading
# outputs (core/lessons/grade_csv, class_summary, report_html). Dear ImGui is compiled from Debian's source package
# (libimgui-dev ships no sources); GLM, nlohmann-json, stb and tinyobjloader are Debian's
# headers. The page: build-web/gltutor.html, gltutor.js, gltutor.wasm and gltutor.data (the
# models and fonts).

set(GLTUTOR_IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui's sources (Debian's source package imgui)")
if(NOT EXISTS "${GLTUTOR_IMGUI_SOURCE_DIR}/imgui.cpp")
  message(FATAL_ERROR "GLTUTOR_IMGUI_SOURCE_DIR must name Dear ImGui's sources (scripts/web.sh fetches them)")
endif()
set(GLTUTOR_HOST_INCLUDE "/usr/include" CACHE PATH "Where Debian's header-only libraries are")

# Only the host's header-only libraries, not its C library: a folder of links to them.
set(host_include ${PROJECT_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_include})
foreach(lib glm nlohmann)
  file(CREATE_LINK ${GLTUTOR_HOST_INCLUDE}/${lib} ${host_include}/${lib} SYMBOLIC)
endforeach()
foreach(h stb/stb_image.h stb/stb_image_write.h tiny_obj_loader.h)
  get_filename_component(name ${h} NAME)
  file(CREATE_LINK ${GLTUTOR_HOST_INCLUDE}/${h} ${host_include}/${name} SYMBOLIC)
endforeach()

set(GLTUTOR_WEB_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH "DejaVu fonts (fonts-dejavu-core)")

set(web_flags -fexceptions)
add_compile_options(${web_flags})
add_compile_definitions(GLTUTOR_FONT="/fonts/DejaVuSansMono.ttf" IMGUI_IMPL_OPENGL_ES3)
# misc/cpp: imgui_stdlib.h, the std::string InputText the Shader page edits the student's GLSL with.
include_directories(${PROJECT_SOURCE_DIR} ${GLTUTOR_IMGUI_SOURCE_DIR} ${GLTUTOR_IMGUI_SOURCE_DIR}/misc/cpp)
include_directories(SYSTEM ${host_include})

add_library(web_imgui STATIC
  ${GLTUTOR_IMGUI_SOURCE_DIR}/imgui.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/imgui_draw.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/imgui_tables.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/imgui_widgets.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/misc/cpp/imgui_stdlib.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/backends/imgui_impl_glfw.cpp
  ${GLTUTOR_IMGUI_SOURCE_DIR}/backends/imgui_impl_opengl3.cpp)
target_compile_options(web_imgui PRIVATE -w)  # not ours to warn about

# All of core but what needs fixed function, OSMesa or threads of its own.
file(GLOB_RECURSE web_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
list(FILTER web_core_sources EXCLUDE REGEX "/core/(render/render|render/execute_gl|render/offscreen|image/sweep|image/text|lessons/grade|lessons/grade_csv|lessons/class_summary|lessons/report_html)\\.cpp$")
add_library(web_core STATIC ${web_core_sources}
  app/web/tinyobjloader.cpp)
set_source_files_properties(core/code/export.cpp core/code/export_gl33.cpp PROPERTIES COMPILE_DEFINITIONS GLTUTOR_VERSION="${PROJECT_VERSION}")

file(GLOB_RECURSE web_ui_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.cpp)
add_library(web_ui STATIC ${web_ui_sources})

add_executable(gltutor app/web_main.cpp app/glfw_keys.cpp app/web/gl_state_cache.cpp app/web/page_present.cpp
  app/web/a11y_mirror.cpp app/web/touch_input.cpp
  app/web/lesson_site.cpp app/web/site_host.cpp app/web/site_paths.cpp)
target_link_libraries(gltutor PRIVATE web_ui web_core web_imgui)
set(web_link
  ${web_flags} -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=64MB -sENVIRONMENT=web -sEXIT_RUNTIME=0
  "-sEXPORTED_FUNCTIONS=_main,_malloc,_free"
  "-sEXPORTED_RUNTIME_METHODS=FS,ccall,UTF8ToString"
  # SHELL: keeps CMake from merging the repeated --preload-file flags.
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/data/models@/share/gltutor/models"
  "SHELL:--preload-file ${GLTUTOR_WEB_FONT_DIR}/DejaVuSansMono.ttf@/fonts/DejaVuSansMono.ttf"
  "SHELL:--preload-file ${GLTUTOR_WEB_FONT_DIR}/DejaVuSans.ttf@/fonts/DejaVuSans.ttf")
target_link_options(gltutor PRIVATE ${web_link})
set_target_properties(gltutor PROPERTIES SUFFIX ".js")
# The page itself, beside what it loads.
configure_file(app/web/gltutor.html ${PROJECT_BINARY_DIR}/gltutor.html COPYONLY)
