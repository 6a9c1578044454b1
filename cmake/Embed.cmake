# lightlab_embed(TARGET NAMESPACE_SYMBOL FILES...): turns files into a C++ source that holds each file's bytes,
# so the programs find their shaders and assets from any working folder.
# Each file becomes `extern const std::string_view k_<name as C identifier>` in lightlab::embedded,
# e.g. lighting.vert -> k_lighting_vert.
function(lightlab_embed target)
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp)
  set(out_hpp ${CMAKE_CURRENT_BINARY_DIR}/include/lightlab/${target}.hpp)
  set(inputs)
  foreach(f IN LISTS ARGN)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" inputs_arg "${inputs}")
  add_custom_command(
    OUTPUT ${out_cpp} ${out_hpp}
    COMMAND ${CMAKE_COMMAND} -DOUT_CPP=${out_cpp} -DOUT_HPP=${out_hpp} "-DINPUTS=${inputs_arg}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
    DEPENDS ${inputs} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
    COMMENT "Embedding ${target} files"
    VERBATIM)
  add_library(${target} STATIC ${out_cpp} ${out_hpp})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
endfunction()
