# mocast_render: OpenGL 3.3 core through glad, the offscreen (OSMesa) and window (GLFW) targets,
# the scene renderer and Dear ImGui's GL3 backend. No LibTorch, no file formats.
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# glad: a GL 3.3 core loader generated offline (--reproducible keeps it from downloading specs).
find_program(GLAD_EXE glad REQUIRED)
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXE} --api gl:core=3.3 --out-path ${GLAD_DIR} --reproducible --quiet c --loader
  COMMENT "glad: generating the GL 3.3 core loader")
add_library(mocast_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(mocast_glad PUBLIC ${GLAD_DIR}/include)
set_target_properties(mocast_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(mocast_glad PUBLIC ${CMAKE_DL_LIBS})

# Shaders are files in shaders/, embedded into the binary at configure time.
file(GLOB MOCAST_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
# An edited shader re-runs the configure step, which embeds it again.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MOCAST_SHADER_FILES})
set(MOCAST_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
set(body "// Generated from shaders/*.glsl by src/render/CMakeLists.txt: do not edit.\n#include \"render/embedded_shaders.h\"\nnamespace mocast::render {\nconst std::vector<EmbeddedShader>& embeddedShaders() {\n  static const std::vector<EmbeddedShader> shaders = {\n")
foreach(f ${MOCAST_SHADER_FILES})
  get_filename_component(name ${f} NAME)
  file(READ ${f} text)
  string(APPEND body "    {\"${name}\", R\"MOCAST_GLSL(${text})MOCAST_GLSL\"},\n")
endforeach()
string(APPEND body "  };\n  return shaders;\n}\n}  // namespace mocast::render\n")
file(GENERATE OUTPUT ${MOCAST_SHADER_CPP} CONTENT "${body}")

# Dear ImGui's OpenGL3 backend, compiled from Debian's shipped source against glad, so that it also
# works in an OSMesa context (the prebuilt one in libimgui.a loads GL through libGL/GLX).
add_library(mocast_imgui_gl3 OBJECT /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
target_compile_definitions(mocast_imgui_gl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(mocast_imgui_gl3 PRIVATE -include glad/gl.h -w)
target_include_directories(mocast_imgui_gl3 PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(mocast_imgui_gl3 PUBLIC mocast_glad)
set_target_properties(mocast_imgui_gl3 PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(mocast_render STATIC
  camera.cpp
  colormap.cpp
  gl_check.cpp
  image.cpp
  offscreen_context.cpp
  overlay.cpp
  renderer.cpp
  shader.cpp
  ui_gate.cpp
  window_context.cpp
  ${MOCAST_SHADER_CPP}
  $<TARGET_OBJECTS:mocast_imgui_gl3>
)
target_include_directories(mocast_render PUBLIC ${CMAKE_SOURCE_DIR}/src /usr/include/imgui /usr/include/imgui/backends)
target_compile_definitions(mocast_render PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
target_link_libraries(mocast_render PUBLIC mocast_glad glm::glm PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::STB glfw mocast_base)
mocast_check_room(render mocast_render)
